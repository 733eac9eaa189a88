// bipedevo-keygen: a CURVE key pair for a master, a worker or a status client.
//   bipedevo-keygen --out DIR --name NAME   writes DIR/NAME.pub and DIR/NAME.key (0600)
#include <iostream>

#include <CLI/CLI.hpp>

#include "common/net/curve.h"

int main(int argc, char** argv) {
  CLI::App app{"bipedevo-keygen: writes a CURVE key pair (NAME.pub, NAME.key)"};
  std::string out = ".", name;
  app.add_option("--out", out, "folder (default .)");
  app.add_option("--name", name, "key name, e.g. master or worker-node17")->required();
  CLI11_PARSE(app, argc, argv);
  try {
    bipedevo::write_curve_keypair(out, name, bipedevo::generate_curve_keypair());
    std::cout << out << "/" << name << ".pub\n" << out << "/" << name << ".key\n";
    return 0;
  } catch (const std::exception& error) {
    std::cerr << "bipedevo-keygen: " << error.what() << "\n";
    return 1;
  }
}
