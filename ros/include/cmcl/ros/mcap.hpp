#pragma once
/// MCAP files (docs/ros.md, "The MCAP file"): a writer of chunked, zstd-compressed files with
/// their message indexes and a summary (schemas, channels, statistics, chunk and metadata indexes,
/// summary offsets), so that a player seeks without reading the data; and a reader that checks a
/// whole file before anything is read from it.

#include "cmcl/core/output_file.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace cmcl::ros {

using StringMap = std::map<std::string, std::string>;

struct McapOptions {
  std::string profile = "ros2";
  std::size_t chunk_bytes = 4 << 20;  ///< a chunk is closed once its records exceed this, uncompressed
  int zstd_level = 3;                 ///< 0: chunks stored uncompressed
};

/// Writes an MCAP file that appears under its name only at close() (cmcl/output_file.hpp).
class McapWriter {
 public:
  /// Throws cmcl::WriteError.
  McapWriter(const std::filesystem::path& path, const McapOptions& options = {});
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  /// A schema; its id (from 1).
  std::uint16_t add_schema(const std::string& name, const std::string& encoding, const std::string& data);
  /// A channel on `schema`; its id (from 0).
  std::uint16_t add_channel(std::uint16_t schema, const std::string& topic, const std::string& message_encoding,
                            const StringMap& metadata = {});
  /// A message; log times must not decrease within a channel for players to stream it in order.
  void write(std::uint16_t channel, std::uint64_t log_time_ns, std::string_view data);
  /// A metadata record (a name and string pairs).
  void add_metadata(const std::string& name, const StringMap& metadata);
  /// An attachment (a file carried in the recording).
  void add_attachment(const std::string& name, const std::string& media_type, std::uint64_t log_time_ns, std::string_view data);
  /// Closes the last chunk, writes the summary and the footer, and renames the file into place.
  void close();

  std::uint64_t message_count() const { return message_count_; }
  /// Messages written on each channel, by channel id.
  const std::map<std::uint16_t, std::uint64_t>& channel_counts() const { return channel_counts_; }
  std::optional<std::uint64_t> start_ns() const { return start_ns_; }
  std::uint64_t end_ns() const { return end_ns_; }

 private:
  void emit(std::string_view record);
  void close_chunk();

  McapOptions options_;
  OutputFile file_;
  std::uint64_t offset_ = 0;
  std::uint32_t data_crc_ = 0;
  std::vector<std::string> schema_records_, channel_records_;
  std::vector<std::string> chunk_indexes_, metadata_indexes_, attachment_indexes_;
  std::string chunk_;                                         ///< records of the open chunk, uncompressed
  std::map<std::uint16_t, std::string> chunk_message_index_;  ///< per channel: (log time, offset) pairs
  std::uint64_t chunk_start_ns_ = 0, chunk_end_ns_ = 0;
  std::map<std::uint16_t, std::uint64_t> channel_counts_;
  std::map<std::uint16_t, std::uint32_t> sequence_;
  std::uint64_t message_count_ = 0, chunk_count_ = 0, metadata_count_ = 0, attachment_count_ = 0;
  std::optional<std::uint64_t> start_ns_;
  std::uint64_t end_ns_ = 0;
  bool closed_ = false;
};

/// Bytes that are not a valid MCAP file: what() reads "PATH: byte OFFSET: RECORD: problem".
class McapError : public std::runtime_error {
 public:
  McapError(const std::string& path, const std::string& detail) : std::runtime_error(path + ": " + detail), detail_(detail) {}
  /// what() without the path: "byte OFFSET: RECORD: problem".
  const std::string& detail() const { return detail_; }

 private:
  std::string detail_;
};

struct McapSchema {
  std::uint16_t id = 0;
  std::string name, encoding, data;
};
struct McapChannel {
  std::uint16_t id = 0, schema = 0;
  std::string topic, message_encoding;
  StringMap metadata;
};
struct McapMessage {
  std::uint16_t channel = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time_ns = 0, publish_time_ns = 0;
  std::string data;
  std::uint64_t file_offset = 0;  ///< of its record (in a chunk: of the chunk), for messages about it
};
struct McapAttachment {
  std::string name, media_type;
  std::uint64_t log_time_ns = 0;
  std::string data;
};

/// A whole MCAP file, read and checked: the magic at both ends, every record's length, the CRCs of
/// the data, of each chunk, of each attachment and of the summary, the chunks' compression
/// ("" or zstd) and sizes, and that every message's channel and every channel's schema is defined.
class McapReader {
 public:
  /// Throws McapError naming `path` and the record.
  explicit McapReader(const std::string& path);

  const std::string& path() const { return path_; }
  const std::string& profile() const { return profile_; }
  const std::map<std::uint16_t, McapSchema>& schemas() const { return schemas_; }
  const std::map<std::uint16_t, McapChannel>& channels() const { return channels_; }
  /// In file order (chunks in order, and records within each).
  const std::vector<McapMessage>& messages() const { return messages_; }
  const std::vector<std::pair<std::string, StringMap>>& metadata() const { return metadata_; }
  const std::vector<McapAttachment>& attachments() const { return attachments_; }
  /// Whether the file has a summary with chunk indexes (a player can seek in it).
  bool indexed() const { return indexed_; }

 private:
  void read_data(std::string_view file);
  /// The records of a chunk, or one record outside chunks, at file offset `base`.
  void read_records(std::string_view records, std::uint64_t base, bool in_chunk);

  std::string path_, profile_;
  std::map<std::uint16_t, McapSchema> schemas_;
  std::map<std::uint16_t, McapChannel> channels_;
  std::vector<McapMessage> messages_;
  std::vector<std::pair<std::string, StringMap>> metadata_;
  std::vector<McapAttachment> attachments_;
  bool indexed_ = false;
};

}  // namespace cmcl::ros
