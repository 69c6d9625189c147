// distill_pipeline: see distill_pipeline/cli.hpp.
#include <iostream>

#include "distill_pipeline/cli.hpp"

int main(int argc, char** argv) {
  return distill_pipeline::run_cli(argc, argv, std::cout, std::cerr);
}
