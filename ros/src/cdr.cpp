#include "cmcl/ros/cdr.hpp"

namespace cmcl::ros {

void CdrWriter::put_string(std::string_view text) {
  put(static_cast<std::uint32_t>(text.size() + 1));
  bytes_.append(text);
  bytes_.push_back('\0');
}

CdrReader::CdrReader(std::string_view bytes) : bytes_(bytes) {
  if (bytes.size() < 4) throw CdrError("message of " + std::to_string(bytes.size()) + " bytes, shorter than the CDR header");
  if (bytes[0] != 0 || bytes[1] != 1) {
    throw CdrError("encapsulation " + std::to_string(static_cast<unsigned char>(bytes[0])) + " " +
                   std::to_string(static_cast<unsigned char>(bytes[1])) + ", expected 0 1 (CDR, little-endian)");
  }
}

std::string CdrReader::get_string() {
  const auto length = get<std::uint32_t>();
  if (length == 0) throw CdrError("string of length 0 at byte " + std::to_string(offset_) + ", expected its terminating NUL counted");
  need(length);
  if (bytes_[offset_ + length - 1] != '\0') throw CdrError("string at byte " + std::to_string(offset_) + " without its terminating NUL");
  std::string out(bytes_.substr(offset_, length - 1));
  offset_ += length;
  return out;
}

std::size_t CdrReader::get_count(std::size_t min_element_bytes) {
  const std::size_t count = get<std::uint32_t>();
  if (min_element_bytes > 0 && count > left() / min_element_bytes) {
    throw CdrError("sequence of " + std::to_string(count) + " elements at byte " + std::to_string(offset_) + ", but only " +
                   std::to_string(left()) + " bytes are left");
  }
  return count;
}

void CdrReader::align(std::size_t size) {
  const std::size_t aligned = 4 + (offset_ - 4 + size - 1) / size * size;
  need(aligned - offset_);
  offset_ = aligned;
}

void CdrReader::need(std::size_t n) const {
  if (n > bytes_.size() - offset_) {
    throw CdrError("message ends at byte " + std::to_string(bytes_.size()) + ", " + std::to_string(n) + " more bytes needed at byte " +
                   std::to_string(offset_));
  }
}

}  // namespace cmcl::ros
