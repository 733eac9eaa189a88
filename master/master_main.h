// bipedevo-master's program: flags, signals, the evaluator, the run. main.cpp only calls it.
#pragma once

namespace bipedevo {

int master_main(int argc, char** argv);

}  // namespace bipedevo
