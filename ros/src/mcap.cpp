#include "cmcl/ros/mcap.hpp"

#include <zlib.h>
#include <zstd.h>

#include <cstring>
#include <fstream>
#include <limits>
#include <memory>
#include <vector>

namespace cmcl::ros {
namespace {

constexpr std::string_view kMagic("\x89MCAP0\r\n", 8);
constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t{4} << 30;

enum Op : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

const char* op_name(std::uint8_t op) {
  static constexpr const char* kNames[] = {"unknown",  "header",         "footer",         "schema",     "channel",          "message",
                                           "chunk",    "message index",  "chunk index",    "attachment", "attachment index", "statistics",
                                           "metadata", "metadata index", "summary offset", "data end"};
  return op <= kDataEnd ? kNames[op] : "unknown";
}

std::uint32_t crc32_update(std::uint32_t crc, std::string_view bytes) {
  while (!bytes.empty()) {
    const auto n = static_cast<uInt>(std::min<std::size_t>(bytes.size(), std::numeric_limits<uInt>::max()));
    crc = static_cast<std::uint32_t>(::crc32(crc, reinterpret_cast<const Bytef*>(bytes.data()), n));
    bytes.remove_prefix(n);
  }
  return crc;
}

/// Little-endian record fields, as MCAP lays them out.
struct Fields {
  std::string bytes;
  template <class T>
  Fields& put(T v) {
    bytes.append(reinterpret_cast<const char*>(&v), sizeof v);
    return *this;
  }
  Fields& str(std::string_view s) {
    put(static_cast<std::uint32_t>(s.size()));
    bytes.append(s);
    return *this;
  }
  Fields& map(const StringMap& m) {
    Fields pairs;
    for (const auto& [k, v] : m) pairs.str(k).str(v);
    return str(pairs.bytes);
  }
};

std::string record(Op op, std::string_view content) {
  Fields f;
  f.put(static_cast<std::uint8_t>(op)).put(static_cast<std::uint64_t>(content.size()));
  f.bytes.append(content);
  return std::move(f.bytes);
}

}  // namespace

McapWriter::McapWriter(const std::filesystem::path& path, const McapOptions& options)
    : options_(options), file_(path, Durability::kAtomic) {
  emit(kMagic);
  emit(record(kHeader, Fields().str(options_.profile).str("cmcl").bytes));
}

McapWriter::~McapWriter() = default;

void McapWriter::emit(std::string_view bytes) {
  file_.write(bytes);
  data_crc_ = crc32_update(data_crc_, bytes);
  offset_ += bytes.size();
}

std::uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding, const std::string& data) {
  const auto id = static_cast<std::uint16_t>(schema_records_.size() + 1);
  schema_records_.push_back(record(kSchema, Fields().put(id).str(name).str(encoding).str(data).bytes));
  emit(schema_records_.back());
  return id;
}

std::uint16_t McapWriter::add_channel(std::uint16_t schema, const std::string& topic, const std::string& message_encoding,
                                      const StringMap& metadata) {
  const auto id = static_cast<std::uint16_t>(channel_records_.size());
  channel_records_.push_back(record(kChannel, Fields().put(id).put(schema).str(topic).str(message_encoding).map(metadata).bytes));
  emit(channel_records_.back());
  channel_counts_[id] = 0;
  return id;
}

void McapWriter::write(std::uint16_t channel, std::uint64_t log_time_ns, std::string_view data) {
  if (chunk_.empty()) chunk_start_ns_ = log_time_ns, chunk_end_ns_ = log_time_ns;
  chunk_start_ns_ = std::min(chunk_start_ns_, log_time_ns), chunk_end_ns_ = std::max(chunk_end_ns_, log_time_ns);
  Fields index;
  index.put(log_time_ns).put(static_cast<std::uint64_t>(chunk_.size()));
  chunk_message_index_[channel] += index.bytes;
  Fields head;
  head.put(static_cast<std::uint8_t>(kMessage)).put(static_cast<std::uint64_t>(2 + 4 + 8 + 8 + data.size()));
  head.put(channel).put(sequence_[channel]++).put(log_time_ns).put(log_time_ns);
  chunk_ += head.bytes;
  chunk_.append(data);
  ++message_count_, ++channel_counts_[channel];
  start_ns_ = std::min(start_ns_.value_or(log_time_ns), log_time_ns), end_ns_ = std::max(end_ns_, log_time_ns);
  if (chunk_.size() >= options_.chunk_bytes) close_chunk();
}

void McapWriter::close_chunk() {
  if (chunk_.empty()) return;
  std::string compressed;
  std::string compression;
  if (options_.zstd_level > 0) {
    compressed.resize(ZSTD_compressBound(chunk_.size()));
    const std::size_t n = ZSTD_compress(compressed.data(), compressed.size(), chunk_.data(), chunk_.size(), options_.zstd_level);
    if (ZSTD_isError(n)) throw WriteError(file_.path(), std::string("zstd: ") + ZSTD_getErrorName(n));
    compressed.resize(n);
    compression = "zstd";
  } else {
    compressed = chunk_;
  }
  Fields chunk;
  chunk.put(chunk_start_ns_).put(chunk_end_ns_).put(static_cast<std::uint64_t>(chunk_.size())).put(crc32_update(0, chunk_));
  chunk.str(compression).put(static_cast<std::uint64_t>(compressed.size()));
  chunk.bytes += compressed;
  const std::uint64_t chunk_start = offset_;
  emit(record(kChunk, chunk.bytes));
  const std::uint64_t chunk_length = offset_ - chunk_start;
  Fields offsets;
  const std::uint64_t indexes_start = offset_;
  for (const auto& [channel, entries] : chunk_message_index_) {
    offsets.put(channel).put(offset_);
    emit(record(kMessageIndex, Fields().put(channel).str(entries).bytes));
  }
  Fields index;
  index.put(chunk_start_ns_).put(chunk_end_ns_).put(chunk_start).put(chunk_length).str(offsets.bytes);
  index.put(offset_ - indexes_start).str(compression).put(static_cast<std::uint64_t>(compressed.size()));
  index.put(static_cast<std::uint64_t>(chunk_.size()));
  chunk_indexes_.push_back(record(kChunkIndex, index.bytes));
  chunk_.clear(), chunk_message_index_.clear();
  ++chunk_count_;
}

void McapWriter::add_metadata(const std::string& name, const StringMap& metadata) {
  const std::uint64_t start = offset_;
  emit(record(kMetadata, Fields().str(name).map(metadata).bytes));
  metadata_indexes_.push_back(record(kMetadataIndex, Fields().put(start).put(offset_ - start).str(name).bytes));
  ++metadata_count_;
}

void McapWriter::add_attachment(const std::string& name, const std::string& media_type, std::uint64_t log_time_ns, std::string_view data) {
  Fields content;
  content.put(log_time_ns).put(log_time_ns).str(name).str(media_type).put(static_cast<std::uint64_t>(data.size()));
  content.bytes.append(data);
  content.put(crc32_update(0, content.bytes));
  const std::uint64_t start = offset_;
  emit(record(kAttachment, content.bytes));
  Fields index;
  index.put(start).put(offset_ - start).put(log_time_ns).put(log_time_ns).put(static_cast<std::uint64_t>(data.size()));
  attachment_indexes_.push_back(record(kAttachmentIndex, index.str(name).str(media_type).bytes));
  ++attachment_count_;
}

void McapWriter::close() {
  if (closed_) return;
  close_chunk();
  emit(record(kDataEnd, Fields().put(data_crc_).bytes));
  const std::uint64_t summary_start = offset_;
  std::uint32_t summary_crc = 0;
  std::string offsets;
  const auto group = [&](Op op, const std::vector<std::string>& records) {
    if (records.empty()) return;
    const std::uint64_t start = offset_;
    for (const auto& r : records) {
      file_.write(r), summary_crc = crc32_update(summary_crc, r), offset_ += r.size();
    }
    offsets += record(kSummaryOffset, Fields().put(static_cast<std::uint8_t>(op)).put(start).put(offset_ - start).bytes);
  };
  group(kSchema, schema_records_);
  group(kChannel, channel_records_);
  Fields counts;
  for (const auto& [channel, count] : channel_counts_) counts.put(channel).put(count);
  Fields stats;
  stats.put(message_count_)
      .put(static_cast<std::uint16_t>(schema_records_.size()))
      .put(static_cast<std::uint32_t>(channel_records_.size()));
  stats.put(static_cast<std::uint32_t>(attachment_count_)).put(static_cast<std::uint32_t>(metadata_count_));
  stats.put(static_cast<std::uint32_t>(chunk_count_)).put(start_ns_.value_or(0)).put(end_ns_).str(counts.bytes);
  group(kStatistics, {record(kStatistics, stats.bytes)});
  group(kChunkIndex, chunk_indexes_);
  group(kAttachmentIndex, attachment_indexes_);
  group(kMetadataIndex, metadata_indexes_);
  const std::uint64_t summary_offset_start = offset_;
  file_.write(offsets), summary_crc = crc32_update(summary_crc, offsets), offset_ += offsets.size();
  Fields footer;
  footer.put(static_cast<std::uint8_t>(kFooter)).put(std::uint64_t{8 + 8 + 4}).put(summary_start).put(summary_offset_start);
  summary_crc = crc32_update(summary_crc, footer.bytes);
  footer.put(summary_crc);
  file_.write(footer.bytes);
  file_.write(kMagic);
  file_.commit();
  closed_ = true;
}

// ---- reading ----

namespace {

/// Reads the fields of one record's content; every overrun is an McapError naming the record.
class Cursor {
 public:
  Cursor(std::string_view bytes, const std::string& path, std::string where) : bytes_(bytes), path_(path), where_(std::move(where)) {}
  template <class T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, bytes_.data() + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  std::string_view str() { return take(get<std::uint32_t>()); }
  std::string_view take(std::uint64_t n) {
    need(n);
    const auto out = bytes_.substr(at_, n);
    at_ += n;
    return out;
  }
  StringMap map() {
    Cursor pairs(str(), path_, where_);
    StringMap out;
    while (!pairs.done()) {
      std::string key(pairs.str());
      out[key] = std::string(pairs.str());
    }
    return out;
  }
  std::string_view rest() { return take(bytes_.size() - at_); }
  bool done() const { return at_ == bytes_.size(); }
  [[noreturn]] void fail(const std::string& problem) const { throw McapError(path_, where_ + ": " + problem); }

 private:
  void need(std::uint64_t n) const {
    if (n > bytes_.size() - at_)
      fail("a field needs " + std::to_string(n) + " bytes where " + std::to_string(bytes_.size() - at_) + " are left");
  }
  std::string_view bytes_;
  std::size_t at_ = 0;
  const std::string& path_;
  std::string where_;
};

/// A chunk's zstd records, decompressed as they come, so memory grows with what the data really
/// hold and never past `size`, the uncompressed size the chunk claims.
std::string unzstd(std::string_view compressed, std::uint64_t size, const Cursor& c) {
  const std::unique_ptr<ZSTD_DStream, std::size_t (*)(ZSTD_DStream*)> stream(ZSTD_createDStream(), ZSTD_freeDStream);
  std::string out;
  std::vector<char> block(ZSTD_DStreamOutSize());
  ZSTD_inBuffer in{compressed.data(), compressed.size(), 0};
  while (true) {
    ZSTD_outBuffer piece{block.data(), block.size(), 0};
    const std::size_t left = ZSTD_decompressStream(stream.get(), &piece, &in);
    if (ZSTD_isError(left)) c.fail(std::string("zstd: ") + ZSTD_getErrorName(left) + " (the chunk is corrupt)");
    if (piece.pos > size - out.size()) c.fail("decompresses to more than the " + std::to_string(size) + " bytes it claims");
    out.append(block.data(), piece.pos);
    if (in.pos == in.size && piece.pos < piece.size) break;  // all input taken, all output flushed
  }
  if (out.size() != size) c.fail("decompresses to " + std::to_string(out.size()) + " bytes, not " + std::to_string(size));
  return out;
}

}  // namespace

McapReader::McapReader(const std::string& path) : path_(path) {
  std::error_code error;
  const auto size = std::filesystem::file_size(path, error);
  if (error) throw McapError(path, "cannot read: " + error.message());
  if (size > kMaxFileBytes) throw McapError(path, std::to_string(size) + " bytes, more than the 4 GiB an MCAP file may have here");
  std::ifstream in(path, std::ios::binary);
  std::string file(static_cast<std::size_t>(size), '\0');
  if (!in.read(file.data(), static_cast<std::streamsize>(file.size()))) throw McapError(path, "cannot read");
  read_data(file);
}

void McapReader::read_data(std::string_view file) {
  const auto fail_at = [&](std::uint64_t at, const std::string& problem) {
    throw McapError(path_, "byte " + std::to_string(at) + ": " + problem + ", expected an MCAP file");
  };
  if (file.substr(0, 8) != kMagic) fail_at(0, "no MCAP magic at the start");
  std::uint64_t at = 8;
  std::uint32_t data_crc = crc32_update(0, kMagic);
  bool seen_header = false, data_ended = false;
  std::uint64_t unpacked = 0;
  bool footer_read = false;
  while (true) {
    if (file.size() - at < 9) {
      if (at + 8 == file.size() && file.substr(at) == kMagic && footer_read) break;
      if (at + 8 == file.size() && footer_read) fail_at(at, "the closing magic is damaged");
      fail_at(at, data_ended ? "the file ends without its footer and closing magic (truncated?)"
                             : "the file ends without a data end record (truncated?)");
    }
    const auto op = static_cast<std::uint8_t>(file[at]);
    std::uint64_t length;
    std::memcpy(&length, file.data() + at + 1, 8);
    if (length > file.size() - at - 9) {
      fail_at(at, std::string(op_name(op)) + " record of " + std::to_string(length) + " bytes, but the file ends at byte " +
                      std::to_string(file.size()) + " (truncated?)");
    }
    const std::string_view whole = file.substr(at, 9 + length);
    const std::string_view content = whole.substr(9);
    const std::string where = "byte " + std::to_string(at) + ": " + op_name(op) + " record";
    Cursor c(content, path_, where);
    if (!seen_header) {
      if (op != kHeader) c.fail("the first record is not a header");
      profile_ = std::string(c.str());
      c.str();
      seen_header = true;
      data_crc = crc32_update(data_crc, whole);
    } else if (!data_ended) {
      switch (op) {
        case kDataEnd: {
          const auto crc = c.get<std::uint32_t>();
          if (crc != 0 && crc != data_crc) c.fail("the data section's CRC-32 does not match (the file is corrupt)");
          data_ended = true;
          break;
        }
        case kChunk: {
          c.get<std::uint64_t>(), c.get<std::uint64_t>();
          const auto uncompressed_size = c.get<std::uint64_t>();
          const auto crc = c.get<std::uint32_t>();
          const std::string compression(c.str());
          const std::string_view records = c.take(c.get<std::uint64_t>());
          std::string plain;
          // The chunks' content is held in memory beside the file: at most 4 GiB of it in all.
          unpacked += uncompressed_size;
          if (unpacked > kMaxFileBytes) c.fail("the chunks hold more than 4 GiB uncompressed, more than a bag may have here");
          if (compression.empty()) {
            plain = records;
          } else if (compression == "zstd") {
            plain = unzstd(records, uncompressed_size, c);
          } else {
            c.fail("compression '" + compression + "', expected none or zstd");
          }
          if (plain.size() != uncompressed_size)
            c.fail("holds " + std::to_string(plain.size()) + " bytes, not " + std::to_string(uncompressed_size));
          if (crc != 0 && crc32_update(0, plain) != crc) c.fail("the chunk's CRC-32 does not match (the chunk is corrupt)");
          read_records(plain, at, true);
          break;
        }
        case kAttachment: {
          const auto log_time = c.get<std::uint64_t>();
          c.get<std::uint64_t>();
          McapAttachment a;
          a.name = std::string(c.str()), a.media_type = std::string(c.str()), a.log_time_ns = log_time;
          a.data = std::string(c.take(c.get<std::uint64_t>()));
          const std::size_t covered = content.size() - 4;
          const auto crc = c.get<std::uint32_t>();
          if (crc != 0 && crc != crc32_update(0, content.substr(0, covered))) c.fail("the attachment's CRC-32 does not match");
          attachments_.push_back(std::move(a));
          break;
        }
        default: read_records(whole, at, false);
      }
      if (!data_ended) data_crc = crc32_update(data_crc, whole);
    } else if (op == kFooter) {
      const auto summary_start = c.get<std::uint64_t>();
      c.get<std::uint64_t>();
      const auto summary_crc = c.get<std::uint32_t>();
      footer_read = true;
      if (summary_crc != 0) {
        const std::uint64_t from = summary_start ? summary_start : at;
        if (from > at) c.fail("a summary start beyond the footer");
        if (crc32_update(0, file.substr(from, at + 9 + 16 - from)) != summary_crc) c.fail("the summary's CRC-32 does not match");
      }
      if (at + whole.size() + 8 != file.size()) c.fail("the footer is not followed by the closing magic at the end of the file");
    } else if (op == kChunkIndex) {
      indexed_ = true;
    }
    at += whole.size();
  }
}

void McapReader::read_records(std::string_view records, std::uint64_t base, bool in_chunk) {
  std::uint64_t at = 0;
  while (at < records.size()) {
    const std::string where_prefix = "byte " + std::to_string(base);
    if (records.size() - at < 9)
      throw McapError(path_, where_prefix + (in_chunk ? ": chunk record: a record cut short" : ": a record cut short"));
    const auto op = static_cast<std::uint8_t>(records[at]);
    std::uint64_t length;
    std::memcpy(&length, records.data() + at + 1, 8);
    const std::string where = where_prefix + ": " +
                              (in_chunk ? "chunk record: " + std::string(op_name(op)) + " at " + std::to_string(at) + " in it"
                                        : std::string(op_name(op)) + " record");
    if (length > records.size() - at - 9) throw McapError(path_, where + ": " + std::to_string(length) + " bytes, more than are left");
    Cursor c(records.substr(at + 9, length), path_, where);
    switch (op) {
      case kSchema: {
        McapSchema s;
        s.id = c.get<std::uint16_t>(), s.name = std::string(c.str()), s.encoding = std::string(c.str()), s.data = std::string(c.str());
        if (s.id == 0) c.fail("schema id 0 is reserved");
        schemas_[s.id] = std::move(s);
        break;
      }
      case kChannel: {
        McapChannel ch;
        ch.id = c.get<std::uint16_t>(), ch.schema = c.get<std::uint16_t>(), ch.topic = std::string(c.str());
        ch.message_encoding = std::string(c.str()), ch.metadata = c.map();
        if (ch.schema != 0 && !schemas_.count(ch.schema))
          c.fail("channel " + ch.topic + " refers to schema " + std::to_string(ch.schema) + ", not defined before it");
        channels_[ch.id] = std::move(ch);
        break;
      }
      case kMessage: {
        McapMessage m;
        m.channel = c.get<std::uint16_t>(), m.sequence = c.get<std::uint32_t>(), m.log_time_ns = c.get<std::uint64_t>();
        m.publish_time_ns = c.get<std::uint64_t>(), m.data = std::string(c.rest());
        m.file_offset = base;  // of the chunk, or of the record itself
        if (!channels_.count(m.channel)) c.fail("a message on channel " + std::to_string(m.channel) + ", not defined before it");
        messages_.push_back(std::move(m));
        break;
      }
      case kMetadata: {
        std::string name(c.str());
        metadata_.emplace_back(std::move(name), c.map());
        break;
      }
      case kHeader:
      case kFooter:
      case kChunk:
      case kDataEnd:
        if (in_chunk) c.fail("not allowed inside a chunk");
        break;
      default: break;  // indexes and records of later versions: not needed to read the messages
    }
    at += 9 + length;
  }
}

}  // namespace cmcl::ros
