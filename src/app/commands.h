// gsbump app: the commands. Each takes its parsed options (parseArgs against its row of
// the command table, src/app/command_table.cpp), returns the process exit code and
// reports an error through fail() (src/app/session.h): "gsbump: error: <message>" on
// stderr, one line for usage and input errors; shader and GL failures append the
// driver's log below it.
#pragma once

#include "app/args.h"

namespace gsb {

// The entry point: argv[1] names the command (none: the main job); `gsbump help [CMD]`,
// `gsbump CMD --help` and `-h` print the usage (exit 0).
int runCli(int argc, char** argv);

int cmdMain(const Args& args);     // every scene, egl and osmesa (src/app/compare_cmd.cpp)
int cmdCompare(const Args& args);  // src/app/compare_cmd.cpp
int cmdRender(const Args& args);   // src/app/commands.cpp
int cmdScenes(const Args& args);
int cmdStability(const Args& args);
int cmdBench(const Args& args);

}  // namespace gsb
