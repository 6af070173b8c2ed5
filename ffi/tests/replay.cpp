// The C ABI from C++17, run by `host-sim c-replay` (g++ -std=c++17 -Wall -Wextra -Werror
// -pedantic): the header's types and functions used as a C++ firmware would, linked with the
// emitted tables compiled as C++ (their linkage must hold there too), then the same replay as
// replay.c (outputs.h: stdin one sample per line, stdout every output in the schema's order),
// compared with the Rust monitor by host-sim.
#include <cstdint>
#include <cstdio>
#include <iostream>

#include "outputs.h"
#include "vrs_monitor.h"

extern "C" const VrsBoundaryTables VRS_BOUNDARY_TABLES;

static_assert(sizeof(VrsMonitor) == VRS_MONITOR_SIZE, "VRS_MONITOR_SIZE is not sizeof(VrsMonitor)");
static_assert(alignof(VrsMonitor) == VRS_MONITOR_ALIGN, "VRS_MONITOR_ALIGN is not alignof(VrsMonitor)");
static_assert(sizeof(VrsBoundaryTables) == 4 * VRS_TABLE_WORDS, "VrsBoundaryTables is not VRS_TABLE_WORDS words");

namespace {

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
    float dt = 0.0f;
    VrsInputs in{};
    while (vrs_test_read(stdin, &dt, &in) != 0) {
        const VrsOutputs o = monitor.update(dt, in);
        vrs_test_print(stdout, &o);
    }
    return 0;
}
