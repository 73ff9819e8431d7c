#include <iostream>

#include "app/cli/command.h"

int main(int argc, char** argv) { return ballcloth::cli::runCli(argc, argv, std::cout, std::cerr); }
