// gsbump app: the subcommands. Each returns the process exit code and prints errors as
// one line "gsbump: error: <message>" on stderr.
#pragma once

namespace gsb {

int runCli(int argc, char** argv);

}  // namespace gsb
