#include "protocol/token_file.h"

#include <fstream>
#include <sstream>

namespace nxtmap::protocol {

Result<TokenKey> ReadTokenFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return MakeError(ErrorCode::kInvalidArgument, "--token-file " + path + ": cannot read it");
  std::ostringstream text;
  text << in.rdbuf();
  const std::string token = text.str();
  if (TrimToken(token).empty()) {
    return MakeError(ErrorCode::kInvalidArgument, "--token-file " + path + ": the token is empty");
  }
  return KeyFromToken(token);
}

}  // namespace nxtmap::protocol
