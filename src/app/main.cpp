// gsbump: see `gsbump help` and README.md.
#include "app/commands.h"

int main(int argc, char** argv) { return gsb::runCli(argc, argv); }
