// formbench: batch experiment runner for multi-robot formation planning.
#include "run_cli.hpp"

int main(int argc, char** argv) { return formbench::cli::run_cli(argc, argv); }
