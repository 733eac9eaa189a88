// bipedevo-worker's program: --connect ENDPOINT serves a master; --eval GENOME.json evaluates
// one genome file and prints the result as JSON. main.cpp only calls it.
#pragma once

namespace bipedevo {

int worker_main(int argc, char** argv);

}  // namespace bipedevo
