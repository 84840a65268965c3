#pragma once
/// CSV as RFC 4180 writes it, the one way the project writes and reads its tables (results,
/// exchanges, detections, point sets): fields separated by commas, a field quoted when it holds a
/// comma, a double quote, a line break or leading or trailing space, its quotes doubled. Lines end
/// in LF (a reader also takes CRLF).

#include <string>
#include <string_view>
#include <vector>

namespace cmcl::csv {

/// `text` as one field: as it is, or quoted.
std::string field(std::string_view text);

/// `value` with `decimals` digits after the point (printf's %.*f).
std::string fixed(double value, int decimals);

/// The fields joined by commas, each as `field` writes it.
std::string join(const std::vector<std::string>& fields);
/// The same, ended by LF: one line of a table.
std::string line(const std::vector<std::string>& fields);

/// One record of a CSV text, with the line it starts on (from 1).
struct Record {
  int line = 0;
  std::vector<std::string> fields;
};

/// The records of `text`; empty lines are skipped, and so are lines starting with '#' when
/// `comments` is set. Throws cmcl::InputError naming `file` and the line for a quote left open or
/// text after a closing quote.
std::vector<Record> parse(std::string_view text, const std::string& file, bool comments = false);

}  // namespace cmcl::csv
