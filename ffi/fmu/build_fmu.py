#!/usr/bin/env python3
"""Builds the monitor's FMU (FMI 2.0 co-simulation): `python3 ffi/fmu/build_fmu.py [--out FILE]`.

Compiles ffi/fmu (cargo, release), asks the library for its modelDescription.xml
(`vrs_fmu_model_description`, so the description is the library's own), and zips both as the
standard lays an FMU out: modelDescription.xml and binaries/<platform>/vrs_monitor.<ext>.
Default output: target/fmu/vrs_monitor.fmu. Needs cargo and Python 3 only.
"""

import argparse
import ctypes
import pathlib
import platform
import subprocess
import sys
import zipfile

HERE = pathlib.Path(__file__).resolve().parent
REPO = HERE.parents[1]


def platform_dir():
    system, machine = platform.system(), platform.machine().lower()
    bits = "64" if machine in ("x86_64", "amd64", "aarch64", "arm64") else "32"
    if system == "Linux":
        return f"linux{bits}", "so", "lib"
    if system == "Darwin":
        return f"darwin{bits}", "dylib", "lib"
    if system == "Windows":
        return f"win{bits}", "dll", ""
    sys.exit(f"build_fmu.py: no FMI 2.0 platform name for {system}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=pathlib.Path, default=REPO / "target/fmu/vrs_monitor.fmu", help="the FMU to write")
    args = ap.parse_args()
    print("build_fmu: building the FMU's library (cargo build --release in ffi/fmu)", flush=True)
    subprocess.run(["cargo", "build", "--release", "--quiet", "--manifest-path", str(HERE / "Cargo.toml")], check=True)
    print("build_fmu: writing the model description and the archive", flush=True)
    plat, ext, prefix = platform_dir()
    lib = HERE / "target/release" / f"{prefix}vrs_monitor_fmu.{ext}"
    so = ctypes.CDLL(str(lib))
    so.vrs_fmu_model_description.restype = ctypes.c_char_p
    xml = so.vrs_fmu_model_description()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(args.out, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("modelDescription.xml", xml)
        z.write(lib, f"binaries/{plat}/vrs_monitor.{ext}")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
