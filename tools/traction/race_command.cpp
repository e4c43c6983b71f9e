#include "commands.hpp"
namespace traction::cli {
const char* const kRaceUsage = "usage: traction race LEVEL [options]\n";
int raceCommand(const Args&) { return 2; }
}
