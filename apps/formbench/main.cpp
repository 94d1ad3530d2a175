// formbench: batch experiment runner for multi-robot formation planning.
#include "commands.hpp"

int main(int argc, char** argv) { return formbench::cli::run_cli(argc, argv); }
