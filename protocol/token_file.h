#pragma once
// The shared token file of `--token-file` (protocol/README.md, "Shared token"), read the
// same way by the server, the robot and the conformance suite.

#include <string>

#include "common/result.h"
#include "protocol/hello_proof.h"

namespace nxtmap::protocol {

// The key of the token in the file at `path`. A missing or unreadable file, or one that
// holds only whitespace, is a kInvalidArgument error naming the path.
Result<TokenKey> ReadTokenFile(const std::string& path);

}  // namespace nxtmap::protocol
