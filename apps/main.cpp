// The `skinsim` command: the signal handlers, then the command line (cli.h).
#include "cli.h"
#include "skinsim/core/interrupt.h"

int main(int argc, char** argv) {
  skinsim::install_interrupt_handlers();
  return skinsim::apps::run_cli(argc, argv);
}
