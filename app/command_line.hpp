#pragma once
// The command line this run was started with, as a shell would re-run it; subcommands store it
// in the provenance of what they write.
#include <string>

namespace shellfrag::app {

void remember_command_line(int argc, char** argv);
const std::string& command_line();  // "shellfrag convert a.txt -o 'my file.h5'"

}  // namespace shellfrag::app
