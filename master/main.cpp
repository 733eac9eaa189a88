#include "master/master_main.h"

int main(int argc, char** argv) { return bipedevo::master_main(argc, argv); }
