#include "master/random.h"

#include <sstream>
#include <stdexcept>

namespace bipedevo {

std::string Random::state() const {
  std::ostringstream out;
  out << engine_;
  return out.str();
}

Random Random::from_state(const std::string& text) {
  Random random;
  std::istringstream in(text);
  in >> random.engine_;
  if (in.fail()) throw std::invalid_argument("not a random engine state");
  return random;
}

}  // namespace bipedevo
