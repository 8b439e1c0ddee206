// libFuzzer target: the machine file loader (JSON). A file either loads into a checked machine
// or gives errors, never both; a loaded machine must survive a save and load unchanged.

#include "fuzz_check.h"
#include "hexamill/kinematics/machine_check.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

using namespace hexamill;

// The normal build compiles this file into a replay test (tests/core/hostile.cmake) under another
// name, so that all three targets fit in one executable.
#ifndef HEXAMILL_FUZZ_ENTRY
#define HEXAMILL_FUZZ_ENTRY LLVMFuzzerTestOneInput
#endif

extern "C" int HEXAMILL_FUZZ_ENTRY(const std::uint8_t *data, std::size_t size);

extern "C" int HEXAMILL_FUZZ_ENTRY(const std::uint8_t *data, std::size_t size)
{
    const std::string_view text(reinterpret_cast<const char *>(data), size);
    const MachineLoadResult result = parseMachineJson(text, "fuzz.json");
    const DiagnosticCounts counts = countDiagnostics(result.diagnostics);
    fuzz::checkDiagnostics(result.diagnostics, ~std::uint32_t(0) - 1);
    FUZZ_CHECK(result.ok() == (counts.errors == 0));
    FUZZ_CHECK(result.ok() || !result.errorText().empty());
    if (!result.ok())
        return 0;
    FUZZ_CHECK(checkMachine(*result.machine, "fuzz.json").empty());
    const std::string saved = machineToJson(*result.machine);
    const MachineLoadResult again = parseMachineJson(saved, "saved.json");
    FUZZ_CHECK(again.ok());
    FUZZ_CHECK(machineToJson(*again.machine) == saved);
    return 0;
}
