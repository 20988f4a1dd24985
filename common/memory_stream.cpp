#include "common/memory_stream.h"

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <mutex>

namespace nxtmap {
namespace {

// One direction of the pipe.
struct Channel {
  std::mutex mutex;
  std::condition_variable readable;
  std::deque<std::uint8_t> bytes;
  bool closed = false;
};

class MemoryStream final : public ByteStream {
 public:
  MemoryStream(std::shared_ptr<Channel> in, std::shared_ptr<Channel> out, std::string name)
      : in_(std::move(in)), out_(std::move(out)), name_(std::move(name)) {}
  ~MemoryStream() override { Close(); }

  Result<std::size_t> ReadSome(std::span<std::uint8_t> out, Duration timeout) override {
    std::unique_lock lock(in_->mutex);
    in_->readable.wait_for(lock, timeout, [&] { return !in_->bytes.empty() || in_->closed; });
    if (in_->bytes.empty()) {
      if (in_->closed) return MakeError(ErrorCode::kDisconnected, name_ + ": peer closed");
      return std::size_t{0};
    }
    const std::size_t n = std::min(out.size(), in_->bytes.size());
    std::copy_n(in_->bytes.begin(), n, out.begin());
    in_->bytes.erase(in_->bytes.begin(), in_->bytes.begin() + static_cast<std::ptrdiff_t>(n));
    return n;
  }

  Status WriteAll(std::span<const std::uint8_t> bytes, Duration /*timeout*/) override {
    std::lock_guard lock(out_->mutex);
    if (out_->closed) return MakeError(ErrorCode::kDisconnected, name_ + ": peer closed");
    out_->bytes.insert(out_->bytes.end(), bytes.begin(), bytes.end());
    out_->readable.notify_all();
    return Status::Ok();
  }

  void Close() override {
    for (const auto& ch : {in_, out_}) {
      std::lock_guard lock(ch->mutex);
      ch->closed = true;
      ch->readable.notify_all();
    }
  }

  bool IsOpen() const override {
    std::lock_guard lock(out_->mutex);
    return !out_->closed;
  }

  std::string Describe() const override { return name_; }

 private:
  std::shared_ptr<Channel> in_, out_;
  std::string name_;
};

}  // namespace

std::pair<std::unique_ptr<ByteStream>, std::unique_ptr<ByteStream>> MakeMemoryStreamPair(
    std::string name) {
  auto a_to_b = std::make_shared<Channel>();
  auto b_to_a = std::make_shared<Channel>();
  return {std::make_unique<MemoryStream>(b_to_a, a_to_b, name + "[a]"),
          std::make_unique<MemoryStream>(a_to_b, b_to_a, name + "[b]")};
}

}  // namespace nxtmap
