// ZeroMQ CURVE (authentication and encryption) for the worker and status sockets: key files,
// server and client socket set-up, and a ZAP handler that admits only listed client keys.
#pragma once

#include <atomic>
#include <filesystem>
#include <set>
#include <string>
#include <thread>

#include <zmq.hpp>

namespace bipedevo {

struct CurveKeyPair {
  std::string public_key;  // Z85, 40 characters
  std::string secret_key;
};

// A fresh key pair (zmq_curve_keypair). Throws std::runtime_error if libzmq lacks CURVE.
CurveKeyPair generate_curve_keypair();

// Writes DIR/NAME.pub and DIR/NAME.key (the secret, mode 0600).
void write_curve_keypair(const std::filesystem::path& folder, const std::string& name, const CurveKeyPair& keys);

// Reads a key file (the Z85 key on its first line). Throws std::runtime_error naming the path
// when it is missing or does not hold a 40-character Z85 key.
std::string read_curve_key(const std::filesystem::path& path);

// The public key that belongs to a secret key.
std::string curve_public_key(const std::string& secret_key);

// Every NAME.pub in a folder. Throws std::runtime_error if the folder holds none.
std::set<std::string> read_curve_public_keys(const std::filesystem::path& folder);

void make_curve_server(zmq::socket_t& socket, const std::string& secret_key);
void make_curve_client(zmq::socket_t& socket, const std::string& server_public_key, const std::string& secret_key);

// Answers ZAP requests (inproc://zeromq.zap.01 in `context`) on its own thread: a CURVE client
// whose public key is in `allowed` is admitted, any other is refused and logged (rate-limited).
// Must exist before the server sockets bind.
class CurveAuthenticator {
 public:
  CurveAuthenticator(zmq::context_t& context, std::set<std::string> allowed_public_keys);
  ~CurveAuthenticator();
  CurveAuthenticator(const CurveAuthenticator&) = delete;
  CurveAuthenticator& operator=(const CurveAuthenticator&) = delete;
  [[nodiscard]] std::uint64_t refused() const { return refused_; }

 private:
  void serve();

  zmq::socket_t socket_;
  std::set<std::string> allowed_;
  std::atomic<bool> stopping_{false};
  std::atomic<std::uint64_t> refused_{0};
  std::thread thread_;
};

}  // namespace bipedevo
