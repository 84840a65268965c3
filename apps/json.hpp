#pragma once
/// A minimal JSON writer for the tools' one-line results and summary files.

#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <string_view>

namespace cmcl::apps {

/// Builds one JSON object or array incrementally: `JsonWriter j; j.begin_object(); j.key("a").number(1); ...`
class JsonWriter {
 public:
  JsonWriter& begin_object() { return open('{'); }
  JsonWriter& end_object() { return close('}'); }
  JsonWriter& begin_array() { return open('['); }
  JsonWriter& end_array() { return close(']'); }
  JsonWriter& key(std::string_view k) {
    separator();
    quote(k);
    out_ << ':';
    after_key_ = true;
    return *this;
  }
  JsonWriter& string(std::string_view s) {
    separator();
    quote(s);
    return *this;
  }
  JsonWriter& number(double v) {
    separator();
    if (std::isfinite(v)) {
      std::ostringstream s;
      s.precision(10);
      s << v;
      out_ << s.str();
    } else {
      out_ << "null";
    }
    return *this;
  }
  JsonWriter& integer(long long v) {
    separator();
    out_ << v;
    return *this;
  }
  JsonWriter& unsigned_integer(std::uint64_t v) {
    separator();
    out_ << v;
    return *this;
  }
  JsonWriter& boolean(bool v) {
    separator();
    out_ << (v ? "true" : "false");
    return *this;
  }
  JsonWriter& null() {
    separator();
    out_ << "null";
    return *this;
  }
  std::string str() const { return out_.str(); }

 private:
  JsonWriter& open(char c) {
    separator();
    out_ << c;
    first_ = true;
    return *this;
  }
  JsonWriter& close(char c) {
    out_ << c;
    first_ = false;
    return *this;
  }
  void separator() {
    if (after_key_) {
      after_key_ = false;
      return;
    }
    if (!first_) out_ << ',';
    first_ = false;
  }
  void quote(std::string_view s) {
    out_ << '"';
    for (char c : s) {
      switch (c) {
        case '"': out_ << "\\\""; break;
        case '\\': out_ << "\\\\"; break;
        case '\n': out_ << "\\n"; break;
        case '\t': out_ << "\\t"; break;
        default:
          if (static_cast<unsigned char>(c) < 0x20) {
            out_ << "\\u00" << "0123456789abcdef"[(c >> 4) & 0xF] << "0123456789abcdef"[c & 0xF];
          } else {
            out_ << c;
          }
      }
    }
    out_ << '"';
  }

  std::ostringstream out_;
  bool first_ = true;
  bool after_key_ = false;
};

}  // namespace cmcl::apps
