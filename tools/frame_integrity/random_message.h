#pragma once
// A random valid message of any type (protocol/README.md section 8), built from wire-exact
// values so that it survives Encode and Decode unchanged: the frames nxtmap-frame-integrity
// sends through its noisy channel.

#include "common/rng.h"
#include "protocol/messages.h"

namespace nxtmap::integrity {

// One message of a uniformly drawn type with uniformly drawn valid fields.
protocol::Message RandomMessage(Rng& rng);

}  // namespace nxtmap::integrity
