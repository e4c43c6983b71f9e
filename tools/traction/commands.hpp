#pragma once
// One function per subcommand of the `traction` tool. Each returns the process
// exit code: 0 success, 1 a failed expectation, 2 bad input or usage.
#include <string>
#include <vector>

namespace traction::cli {

using Args = std::vector<std::string>;

/// `traction demo [VEHICLE…]`: gear table, top speeds and stopping distances.
int demoCommand(const Args& args);

/// `traction check LEVEL.json…`: a level's summary, or its errors (exit 2).
int checkCommand(const Args& args);

}  // namespace traction::cli
