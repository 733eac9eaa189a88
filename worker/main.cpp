#include "worker/worker_main.h"

int main(int argc, char** argv) { return bipedevo::worker_main(argc, argv, nullptr); }
