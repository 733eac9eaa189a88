#include "common/net/curve.h"

#include <sys/stat.h>

#include <fstream>
#include <stdexcept>

#include <zmq_addon.hpp>

#include "common/util/json_file.h"
#include "common/util/logging.h"

namespace bipedevo {
namespace {

constexpr std::size_t kZ85KeyLength = 40;

void require_curve() {
  if (zmq_has("curve") == 0) throw std::runtime_error("this libzmq was built without CURVE support");
}

std::string z85_encode(const std::uint8_t* bytes) {
  char text[kZ85KeyLength + 1] = {};
  zmq_z85_encode(text, bytes, 32);
  return text;
}

}  // namespace

CurveKeyPair generate_curve_keypair() {
  require_curve();
  char public_key[kZ85KeyLength + 1] = {}, secret_key[kZ85KeyLength + 1] = {};
  if (zmq_curve_keypair(public_key, secret_key) != 0) throw std::runtime_error("zmq_curve_keypair failed");
  return {public_key, secret_key};
}

void write_curve_keypair(const std::filesystem::path& folder, const std::string& name, const CurveKeyPair& keys) {
  std::filesystem::create_directories(folder);
  write_file_atomically(folder / (name + ".pub"), keys.public_key + "\n");
  const std::filesystem::path secret = folder / (name + ".key");
  write_file_atomically(secret, keys.secret_key + "\n");
  ::chmod(secret.c_str(), 0600);
}

std::string read_curve_key(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open key file");
  std::string key;
  std::getline(in, key);
  while (!key.empty() && (key.back() == '\r' || key.back() == ' ')) key.pop_back();
  std::uint8_t bytes[32];
  if (key.size() != kZ85KeyLength || zmq_z85_decode(bytes, key.c_str()) == nullptr) {
    throw std::runtime_error(path.string() + ": not a CURVE key (expected 40 Z85 characters on the first line)");
  }
  return key;
}

std::string curve_public_key(const std::string& secret_key) {
  require_curve();
  char public_key[kZ85KeyLength + 1] = {};
  if (zmq_curve_public(public_key, secret_key.c_str()) != 0) throw std::runtime_error("not a CURVE secret key");
  return public_key;
}

std::set<std::string> read_curve_public_keys(const std::filesystem::path& folder) {
  std::set<std::string> keys;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
    if (entry.path().extension() == ".pub") keys.insert(read_curve_key(entry.path()));
  }
  if (error) throw std::runtime_error(folder.string() + ": cannot read the folder of client keys: " + error.message());
  if (keys.empty()) throw std::runtime_error(folder.string() + ": holds no client public keys (*.pub)");
  return keys;
}

void make_curve_server(zmq::socket_t& socket, const std::string& secret_key) {
  require_curve();
  socket.set(zmq::sockopt::curve_server, 1);
  socket.set(zmq::sockopt::curve_secretkey, secret_key);
  socket.set(zmq::sockopt::zap_domain, "bipedevo");
}

void make_curve_client(zmq::socket_t& socket, const std::string& server_public_key, const std::string& secret_key) {
  require_curve();
  socket.set(zmq::sockopt::curve_serverkey, server_public_key);
  socket.set(zmq::sockopt::curve_publickey, curve_public_key(secret_key));
  socket.set(zmq::sockopt::curve_secretkey, secret_key);
}

CurveAuthenticator::CurveAuthenticator(zmq::context_t& context, std::set<std::string> allowed_public_keys)
    : socket_(context, zmq::socket_type::rep), allowed_(std::move(allowed_public_keys)) {
  socket_.set(zmq::sockopt::linger, 0);
  socket_.bind("inproc://zeromq.zap.01");
  thread_ = std::thread([this] { serve(); });
}

CurveAuthenticator::~CurveAuthenticator() {
  stopping_ = true;
  thread_.join();
}

void CurveAuthenticator::serve() {
  log::Throttle throttle;
  while (!stopping_) {
    std::vector<zmq::pollitem_t> items{{socket_.handle(), 0, ZMQ_POLLIN, 0}};
    zmq::poll(items, std::chrono::milliseconds(100));
    if (!(items[0].revents & ZMQ_POLLIN)) continue;
    // ZAP 1.0: version, request id, domain, address, identity, mechanism, credentials...
    std::vector<zmq::message_t> request;
    if (!zmq::recv_multipart(socket_, std::back_inserter(request))) continue;
    std::string status = "400", text = "refused";
    std::string client;
    if (request.size() >= 7 && request[5].to_string() == "CURVE" && request[6].size() == 32) {
      client = z85_encode(static_cast<const std::uint8_t*>(request[6].data()));
      if (allowed_.contains(client)) {
        status = "200";
        text = "OK";
      }
    }
    if (status != "200") {
      ++refused_;
      if (throttle.allow()) {
        log::get()->warn("refused a connection from {} with an unknown CURVE key {}",
                         request.size() > 3 ? request[3].to_string() : "?", client.empty() ? "(none)" : client);
      }
    }
    std::vector<zmq::message_t> reply;
    reply.emplace_back(std::string("1.0"));
    reply.emplace_back(request.size() > 1 ? request[1].to_string() : std::string());
    reply.emplace_back(status);
    reply.emplace_back(text);
    reply.emplace_back(client);
    reply.emplace_back();
    zmq::send_multipart(socket_, reply);
  }
}

}  // namespace bipedevo
