// The C ABI from C++17, run by `host-sim c-replay` (g++ -std=c++17 -Wall -Wextra -Werror
// -pedantic): the header's types and functions used as a C++ firmware would, then the same
// replay as replay.c (stdin: dt vx vz thrust mass load_factor density rotor_speed as hex bit
// patterns; stdout per sample: level raw_level input_flags nu_warning nu_caution
// margin_caution margin_warning eta), compared with the Rust monitor by host-sim.
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iostream>

#include "vrs_monitor.h"

extern "C" const VrsBoundaryTables VRS_BOUNDARY_TABLES;

static_assert(sizeof(VrsMonitor) == VRS_MONITOR_SIZE, "VRS_MONITOR_SIZE is not sizeof(VrsMonitor)");
static_assert(alignof(VrsMonitor) == VRS_MONITOR_ALIGN, "VRS_MONITOR_ALIGN is not alignof(VrsMonitor)");
static_assert(sizeof(VrsBoundaryTables) == 4 * VRS_TABLE_WORDS, "VrsBoundaryTables is not VRS_TABLE_WORDS words");

namespace {

float from_bits(std::uint32_t u) {
    float f;
    std::memcpy(&f, &u, sizeof f);
    return f;
}

std::uint32_t to_bits(float f) {
    std::uint32_t u;
    std::memcpy(&u, &f, sizeof u);
    return u;
}

// One monitor, owned by a C++ object (the storage is a member, no heap).
class VrsWarning {
  public:
    std::uint32_t init(const VrsConfig &config, VrsInitError &error) {
        return vrs_monitor_init(&storage_, &config, &VRS_BOUNDARY_TABLES, &error);
    }
    VrsOutputs update(float dt_s, const VrsInputs &inputs) { return vrs_monitor_update(&storage_, dt_s, &inputs); }

  private:
    VrsMonitor storage_{};
};

}  // namespace

int main() {
    if (vrs_abi_version() != VRS_ABI_VERSION) {
        std::cerr << "replay.cpp: the library's ABI version is not the header's\n";
        return 2;
    }
    static VrsWarning monitor;
    VrsConfig config = vrs_config_dauphin();
    VrsInitError error{};
    if (monitor.init(config, error) != VRS_INIT_OK) {
        std::cerr << "replay.cpp: init refused: " << error.field << "\n";
        return 1;
    }
    std::array<std::uint32_t, 8> v{};
    std::cin >> std::hex;
    while (std::cin >> v[0] >> v[1] >> v[2] >> v[3] >> v[4] >> v[5] >> v[6] >> v[7]) {
        VrsInputs in{};
        in.vx_m_s = from_bits(v[1]);
        in.vz_m_s = from_bits(v[2]);
        in.thrust_n = from_bits(v[3]);
        in.mass_kg = from_bits(v[4]);
        in.load_factor = from_bits(v[5]);
        in.density_kg_m3 = from_bits(v[6]);
        in.rotor_speed_rad_s = from_bits(v[7]);
        const VrsOutputs o = monitor.update(from_bits(v[0]), in);
        std::printf("%d %d %d %08x %08x %08x %08x %08x %d\n", static_cast<int>(o.level), static_cast<int>(o.raw_level),
                    static_cast<int>(o.input_flags), static_cast<unsigned>(to_bits(o.warning.nu)),
                    static_cast<unsigned>(to_bits(o.caution.nu)),
                    static_cast<unsigned>(to_bits(o.caution.descent_margin_m_s)),
                    static_cast<unsigned>(to_bits(o.warning.descent_margin_m_s)),
                    static_cast<unsigned>(to_bits(o.eta)), static_cast<int>(o.johnson_2005_inside));
    }
    return 0;
}
