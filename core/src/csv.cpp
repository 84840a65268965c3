#include "cmcl/core/csv.hpp"
#include "cmcl/core/input_error.hpp"

#include <cstdio>

namespace cmcl::csv {

std::string field(std::string_view text) {
  const bool quoted =
      text.find_first_of(",\"\r\n") != std::string_view::npos || (!text.empty() && (text.front() == ' ' || text.back() == ' '));
  if (!quoted) return std::string(text);
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

std::string fixed(double value, int decimals) {
  char b[400];  // %.*f of the largest double with a few decimals
  std::snprintf(b, sizeof b, "%.*f", decimals, value);
  return b;
}

std::string join(const std::vector<std::string>& fields) {
  std::string out;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) out += ',';
    out += field(fields[i]);
  }
  return out;
}

std::string line(const std::vector<std::string>& fields) { return join(fields) + '\n'; }

std::vector<Record> parse(std::string_view text, const std::string& file, bool comments) {
  std::vector<Record> records;
  std::size_t i = 0;
  int line_number = 1;
  const auto at_line_end = [&](std::size_t k) {
    return k == text.size() || text[k] == '\n' || (text[k] == '\r' && (k + 1 == text.size() || text[k + 1] == '\n'));
  };
  const auto skip_line_end = [&] {
    if (i < text.size() && text[i] == '\r') ++i;
    if (i < text.size() && text[i] == '\n') ++i, ++line_number;
  };
  while (i < text.size()) {
    if (at_line_end(i) || (comments && text[i] == '#')) {  // an empty line or a comment
      while (!at_line_end(i)) ++i;
      skip_line_end();
      continue;
    }
    Record record{line_number, {}};
    while (true) {
      std::string value;
      if (i < text.size() && text[i] == '"') {
        const int opened_on = line_number;
        ++i;
        while (true) {
          if (i == text.size()) throw InputError(file, opened_on, "", "a quoted field is not closed");
          if (text[i] == '"') {
            if (i + 1 < text.size() && text[i + 1] == '"') {
              value += '"', i += 2;
              continue;
            }
            ++i;
            break;
          }
          if (text[i] == '\n') ++line_number;
          value += text[i++];
        }
        if (i < text.size() && text[i] != ',' && !at_line_end(i)) {
          throw InputError(file, line_number, "", "text after the closing quote of a field");
        }
      } else {
        while (i < text.size() && text[i] != ',' && !at_line_end(i)) value += text[i++];
      }
      record.fields.push_back(std::move(value));
      if (i < text.size() && text[i] == ',') {
        ++i;
        continue;
      }
      break;
    }
    skip_line_end();
    records.push_back(std::move(record));
  }
  return records;
}

}  // namespace cmcl::csv
