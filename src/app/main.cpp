#include "app/allocator.h"
#include "app/cli.h"

int main(int argc, char** argv) {
  app::tune_allocator();
  return app::main(argc, argv);
}
