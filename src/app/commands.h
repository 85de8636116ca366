// gsbump app: the subcommands. Each returns the process exit code and prints an error
// as "gsbump: error: <message>" on stderr: one line for usage and input errors; shader
// and GL failures append the driver's log below it.
#pragma once

namespace gsb {

int runCli(int argc, char** argv);

}  // namespace gsb
