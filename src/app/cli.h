// The pilsim command line: run, sweep, check (docs/cli.md). Exit status: 0 done, 1 a check
// missed, 2 bad input, 3 an internal error.
#pragma once

namespace app {

int main(int argc, char** argv);

}  // namespace app
