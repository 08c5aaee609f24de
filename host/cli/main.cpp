#include "host/cli/cli.h"

int main(int argc, char** argv) {
  return eglider::run_cli(argc, argv);
}
