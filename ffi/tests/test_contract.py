"""One contract at every interface (pytest, after `host-sim c-replay` has built the FMU's library).

- The output names: the C header's `VrsOutputs` fields flattened by the schema's rule, the
  Python `Monitor.update` keys and stubs, the FMU's output variables, and `host-sim replay`'s CSV
  columns (after `line` and `time_s`) are one list, in one order, with the same units where a
  medium states them.
- The contract descents (`host-sim profile contract`: a descent into the VRS and out with every
  kind of unusable sample, a measured thrust or the weight) give the same values, bit for bit,
  and the same flags through Python's `Monitor` (one sample at a time), Python's `replay` and
  `host-sim replay`. (`host-sim c-replay` holds the C ABI, C++, the FMU through our own importer
  and replay to the Rust crate on the same descents; FMPy is held to replay in ffi/fmu/tests.)
- The flags are named the same everywhere: `vm.InputFlags` and `vm.Status` are the header's
  `VRS_INPUT_` and `VRS_STATUS_` bits.

host-sim is run as a program: $HOST_SIM, else target/debug/host-sim or target/release/host-sim.
"""

import csv
import ctypes
import os
import pathlib
import re
import subprocess

import numpy as np
import pytest

import vrs_monitor as vm

REPO = pathlib.Path(__file__).resolve().parents[2]
HEADER = REPO / "ffi/include/vrs_monitor.h"
UNIT_SUFFIXES = ["_m_s2", "_m_s", "_per_s", "_s"]


@pytest.fixture(scope="session")
def host_sim():
    candidates = [os.environ["HOST_SIM"]] if os.environ.get("HOST_SIM") else []
    candidates += [REPO / "target/debug/host-sim", REPO / "target/release/host-sim"]
    for c in candidates:
        if pathlib.Path(c).is_file():
            return str(c)
    pytest.fail("no host-sim binary: build it (cargo build -p host-sim) or set HOST_SIM")


@pytest.fixture(scope="session")
def fmu_description():
    lib = REPO / "ffi/fmu/target/release/libvrs_monitor_fmu.so"
    if not lib.is_file():
        subprocess.run(["cargo", "build", "--release", "--quiet"], cwd=REPO / "ffi/fmu", check=True)
    so = ctypes.CDLL(str(lib))
    so.vrs_fmu_model_description.restype = ctypes.c_char_p
    return so.vrs_fmu_model_description().decode()


def c_struct(name):
    """The fields of `typedef struct NAME { ... } NAME;` in the header: (type, name)."""
    text = HEADER.read_text()
    body = re.search(r"typedef struct %s \{(.*?)\} %s;" % (name, name), text, re.S).group(1)
    body = re.sub(r"/\*.*?\*/", "", body, flags=re.S)
    return [tuple(d.strip().rsplit(" ", 1)) for d in body.split(";") if d.strip()]


def flatten(name, threshold):
    suffix = next((u for u in UNIT_SUFFIXES if name.endswith(u)), "")
    return f"{name[: len(name) - len(suffix)]}_{threshold}{suffix}"


def header_output_names():
    criterion = [n for _, n in c_struct("VrsCriterion")]
    names = []
    for ty, n in c_struct("VrsOutputs"):
        if ty.endswith("VrsCriterion"):
            names += [flatten(c, n) for c in criterion]
        else:
            names.append(n)
    return names


def fmu_variables(xml, causality):
    return [
        (m.group(1), m.group(3))
        for m in re.finditer(
            r'<ScalarVariable name="(\w+)" valueReference="\d+" causality="(\w+)"[^>]*><(\w+)', xml
        )
        if m.group(2) == causality
    ]


def test_every_interface_names_its_outputs_alike(host_sim, fmu_description, tmp_path):
    schema = [f["name"] for f in vm.OUTPUT_FIELDS]
    assert len(schema) == 26 and len(set(schema)) == 26
    header = header_output_names()
    python = list(vm.Monitor().update(0.02, 1.0, -2.0).keys())
    stub_text = (REPO / "ffi/python/python/vrs_monitor/_native.pyi").read_text()
    stub_block = stub_text[stub_text.index("class Outputs(TypedDict):") : stub_text.index("class VrsError")]
    stubs = re.findall(r"^    (\w+): ", stub_block, re.M)
    fmu = [n for n, _ in fmu_variables(fmu_description, "output")]
    code = subprocess.run([host_sim, "profile", "contract", "-o", str(tmp_path / "c.csv")], capture_output=True)
    assert code.returncode == 0
    subprocess.run([host_sim, "replay", str(tmp_path / "c.csv"), "-o", str(tmp_path / "o.csv")], capture_output=True)
    with open(tmp_path / "o.csv") as f:
        columns = f.readline().strip().split(",")
    assert columns[:2] == ["line", "time_s"]
    for name, got in [("C header", header), ("Python", python), ("stubs", stubs), ("FMU", fmu), ("replay", columns[2:])]:
        assert got == schema, f"{name}: {got}\n  schema: {schema}"


def test_every_interface_names_its_inputs_alike(fmu_description):
    schema = [f["name"] for f in vm.INPUT_FIELDS]
    assert schema[0] == "dt_s"
    header = [n for _, n in c_struct("VrsInputs")]
    fmu = [n for n, _ in fmu_variables(fmu_description, "input")]
    assert header == schema[1:] and fmu == schema[1:]


def test_the_flags_are_the_headers():
    text = HEADER.read_text()
    defined = {m.group(1): int(eval(m.group(2))) for m in re.finditer(r"#define VRS_(?:INPUT|STATUS)_(\w+) \((.*?)\)", text)}
    for enum_ in (vm.InputFlags, vm.Status):
        for flag in enum_:
            prefix = "VRS_INPUT_" if enum_ is vm.InputFlags else "VRS_STATUS_"
            m = re.search(r"#define %s%s \((.*?)\)" % (prefix, flag.name), text)
            assert m, f"{prefix}{flag.name} not in the header"
            assert int(eval(m.group(1))) == flag.value
    assert defined, "no flag constants in the header"
    assert vm.InputFlags(0x1004) == vm.InputFlags.VZ_NOT_FINITE | vm.InputFlags.HOLDING_LAST_LEVEL


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(line for line in f if not line.startswith("#")))
    return {name: [r[i] for r in rows[1:]] for i, name in enumerate(rows[0])}


def bits(values):
    """f32 bits, NaN as one NaN (a CSV carries no payload)."""
    a = np.asarray(values, dtype=np.float32).copy()
    a[np.isnan(a)] = np.float32("nan")
    return a.view(np.uint32)


@pytest.mark.parametrize("thrust", ["measured", "weight"])
def test_the_contract_descent_is_one_through_python_and_replay(host_sim, tmp_path, thrust):
    """Every output of every sample, bit for bit, and every flag: Python's Monitor and replay
    against host-sim replay of the same rows."""
    rows = tmp_path / "contract.csv"
    out = tmp_path / "out.csv"
    assert subprocess.run([host_sim, "profile", "contract", "--thrust", thrust, "-o", str(rows)], capture_output=True).returncode == 0
    done = subprocess.run([host_sim, "replay", str(rows), "-o", str(out)], capture_output=True, text=True)
    assert done.returncode == 3, done.stderr  # unusable samples, listed
    want = read_csv(out)
    p = read_csv(rows)
    t = np.array(p["time_s"], dtype=np.float64)
    cols = {k: np.array(v, dtype=np.float32) for k, v in p.items() if k != "time_s"}
    kw = {k: cols[k] for k in cols if k not in ("vx_m_s", "vz_m_s")}
    r = vm.replay(t, cols["vx_m_s"], cols["vz_m_s"], **kw)
    assert r["rejected"] == [] and len(r["unusable"]) > 50
    m = vm.Monitor()
    one = {f["name"]: [] for f in vm.OUTPUT_FIELDS}
    prev = None
    for i in range(len(t)):
        dt = 0.0 if prev is None else float(np.float32(t[i] - prev))
        prev = t[i]
        args = {k: float(kw[k][i]) for k in kw}
        o = m.update(dt, float(cols["vx_m_s"][i]), float(cols["vz_m_s"][i]), **args)
        for k in one:
            one[k].append(o[k])
    kinds = {f["name"]: f["kind"] for f in vm.OUTPUT_FIELDS}
    assert {0, 1, 2, 3} <= set(int(x) for x in want["level"]), "the descent shows every level"
    for name, kind in kinds.items():
        if kind == "real":
            replayed = bits(np.array(want[name], dtype=np.float64))
            assert np.array_equal(bits(r[name]), replayed), name
            assert np.array_equal(bits(one[name]), replayed), name
        else:
            replayed = [int(x) for x in want[name]]
            assert [int(x) for x in r[name]] == replayed, name
            assert [int(x) for x in one[name]] == replayed, name
    flagged = [int(x) for x in want["input_flags"]]
    assert any(vm.InputFlags(f) & vm.InputFlags.DENSITY_OUT_OF_RANGE for f in flagged)
    bad_thrust = vm.InputFlags.THRUST_OUT_OF_RANGE | vm.InputFlags.THRUST_NOT_FINITE
    assert sum(1 for f in flagged if vm.InputFlags(f) & bad_thrust) >= 4, "a bad thrust of each kind"


def test_python_replays_the_firmwares_own_tables(host_sim, tmp_path):
    """Tables emitted for another envelope: Python with those tables (a file, or GroundTables)
    and host-sim replay --tables of the same file give the same outputs, bit for bit."""
    f = tmp_path / "wide.c"
    args = ["boundary", "--emit", "c", "--mass-kg", "1500,6500", "--density-kg-m3", "0.6,1.5", "--out", str(f)]
    assert subprocess.run([host_sim, *args], capture_output=True).returncode == 0
    rows = tmp_path / "contract.csv"
    subprocess.run([host_sim, "profile", "contract", "-o", str(rows)], check=True, capture_output=True)
    out = tmp_path / "out.csv"
    subprocess.run([host_sim, "replay", str(rows), "--tables", str(f), "-o", str(out)], capture_output=True)
    want = read_csv(out)
    p = read_csv(rows)
    t = np.array(p["time_s"], dtype=np.float64)
    c = {k: np.array(v, dtype=np.float32) for k, v in p.items() if k != "time_s"}
    for tables in (str(f), vm.GroundTables.read(str(f)), vm.GroundTables(envelope={"mass_kg": (1500, 6500), "density_kg_m3": (0.6, 1.5)})):
        r = vm.replay(t, c["vx_m_s"], c["vz_m_s"], thrust_n=c["thrust_n"], density_kg_m3=c["density_kg_m3"], rotor_speed_rad_s=c["rotor_speed_rad_s"], tables=tables)
        for name in ["descent_margin_warning_m_s", "descent_margin_caution_m_s", "eta", "nu_caution"]:
            assert np.array_equal(bits(r[name]), bits(np.array(want[name], dtype=np.float64))), name
    # The default envelope's tables give other margins: the tables are what was replayed.
    r = vm.replay(t, c["vx_m_s"], c["vz_m_s"], thrust_n=c["thrust_n"], density_kg_m3=c["density_kg_m3"], rotor_speed_rad_s=c["rotor_speed_rad_s"])
    assert not np.array_equal(bits(r["descent_margin_caution_m_s"]), bits(np.array(want["descent_margin_caution_m_s"], dtype=np.float64)))
