#include "worker/worker_loop.h"
#include "worker/worker_main.h"

int main(int argc, char** argv) { return bipedevo::worker_main(argc, argv, &bipedevo::run_worker); }
