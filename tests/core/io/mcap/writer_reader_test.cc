// Round trip of the MCAP writer through the project's strict reader: records, CRCs, indexes,
// summary; determinism; no file left behind by a failed write; corruptions detected.
// Source: MCAP specification (mcap.dev/spec).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "core/io/input_error.h"
#include "core/io/mcap/crc32.h"
#include "core/io/mcap/reader.h"
#include "core/io/mcap/writer.h"

namespace dsloc::mcap {
namespace {

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Two channels, 300 messages of growing size over 3 s, small chunks so that there are several.
std::string WriteSample(const std::string& path, Compression c) {
  WriterOptions o;
  o.compression = c;
  o.chunk_size = 4096;
  Writer w(path, o);
  const auto s = w.AddSchema("test.Value", "jsonschema", R"({"type":"object"})");
  const auto a = w.AddChannel(s, "/a", "json", {{"k", "v"}});
  const auto b = w.AddChannel(s, "/b", "json");
  for (int i = 0; i < 300; ++i) {
    const std::uint64_t t = static_cast<std::uint64_t>(i) * 10'000'000;
    w.Write(i % 3 == 0 ? b : a, t, R"({"i":)" + std::to_string(i) + std::string(i % 50, ' ') + "}");
  }
  w.Close();
  return Slurp(path);
}

TEST(Crc32, MatchesTheStandardCheckValue) {
  EXPECT_EQ(ComputeCrc32("123456789"), 0xCBF43926u);
  Crc32 c;
  c.Update("1234");
  c.Update("56789");
  EXPECT_EQ(c.Value(), 0xCBF43926u);
  EXPECT_EQ(ComputeCrc32(""), 0u);
}

class McapRoundTrip : public ::testing::TestWithParam<Compression> {};

TEST_P(McapRoundTrip, ReaderSeesEveryMessageAndIndex) {
  const std::string path =
      ::testing::TempDir() + "mcap_round_trip_" + CompressionName(GetParam()) + ".mcap";
  WriteSample(path, GetParam());
  const McapContents m = ReadMcapFile(path);
  EXPECT_EQ(m.header.library, "dsloc");
  ASSERT_EQ(m.schemas.size(), 1u);
  EXPECT_EQ(m.schemas.at(1).name, "test.Value");
  EXPECT_EQ(m.schemas.at(1).encoding, "jsonschema");
  ASSERT_EQ(m.channels.size(), 2u);
  EXPECT_EQ(m.channels.at(1).topic, "/a");
  EXPECT_EQ(m.channels.at(1).metadata.at("k"), "v");
  EXPECT_EQ(m.channels.at(2).message_encoding, "json");
  ASSERT_EQ(m.messages.size(), 300u);
  for (int i = 0; i < 300; ++i) {
    const Message& msg = m.messages[static_cast<std::size_t>(i)];
    EXPECT_EQ(msg.channel_id, i % 3 == 0 ? 2 : 1);
    EXPECT_EQ(msg.log_time, static_cast<std::uint64_t>(i) * 10'000'000);
    EXPECT_EQ(msg.publish_time, msg.log_time);
    EXPECT_EQ(msg.data.substr(0, 5 + std::to_string(i).size()), R"({"i":)" + std::to_string(i));
  }
  EXPECT_EQ(m.messages[3].sequence, 1u);  // the second message of /b
  EXPECT_GT(m.chunks, 3u);
  EXPECT_EQ(m.chunk_indexes.size(), m.chunks);
  EXPECT_EQ(m.message_indexes, 2 * m.chunks);
  for (const std::string& c : m.chunk_compressions) EXPECT_EQ(c, CompressionName(GetParam()));
  ASSERT_TRUE(m.statistics);
  EXPECT_EQ(m.statistics->message_count, 300u);
  EXPECT_EQ(m.statistics->channel_message_counts.at(2), 100u);
  EXPECT_EQ(m.statistics->message_end_time, 2'990'000'000u);
  EXPECT_EQ(m.summary_offsets.size(), 4u);  // schemas, channels, statistics, chunk indexes
  EXPECT_NE(m.footer.summary_crc, 0u);
}

TEST_P(McapRoundTrip, SameCallsGiveTheSameBytes) {
  const std::string dir = ::testing::TempDir();
  const std::string one = WriteSample(dir + "mcap_same_1.mcap", GetParam());
  const std::string two = WriteSample(dir + "mcap_same_2.mcap", GetParam());
  EXPECT_EQ(one, two);
}

INSTANTIATE_TEST_SUITE_P(Compressions, McapRoundTrip,
                         ::testing::Values(Compression::kNone, Compression::kZstd),
                         [](const auto& param_info) {
                           return param_info.param == Compression::kZstd ? "zstd" : "none";
                         });

TEST(McapWriter, ZstdChunksAreSmallerThanUncompressedOnes) {
  const std::string dir = ::testing::TempDir();
  EXPECT_LT(WriteSample(dir + "mcap_z.mcap", Compression::kZstd).size(),
            WriteSample(dir + "mcap_n.mcap", Compression::kNone).size());
}

TEST(McapWriter, WithoutCloseNothingIsLeftAndTheOldFileStays) {
  const std::string path = ::testing::TempDir() + "mcap_unclosed.mcap";
  { std::ofstream(path) << "old"; }
  {
    Writer w(path);
    const auto c = w.AddChannel(0, "/x", "json");
    w.Write(c, 1, "{}");
  }
  EXPECT_EQ(Slurp(path), "old");
  for (const auto& e : std::filesystem::directory_iterator(::testing::TempDir())) {
    EXPECT_EQ(e.path().filename().string().find(".mcap_unclosed.mcap.tmp"), std::string::npos);
  }
}

TEST(McapWriter, RejectsBadArguments) {
  EXPECT_THROW(Writer(::testing::TempDir() + "no/such/dir/x.mcap"), InputError);
  WriterOptions small;
  small.chunk_size = 10;
  EXPECT_THROW(Writer(::testing::TempDir() + "mcap_small.mcap", small), std::invalid_argument);
  Writer w(::testing::TempDir() + "mcap_bad.mcap");
  EXPECT_THROW(w.AddChannel(3, "/x", "json"), std::invalid_argument);
  EXPECT_THROW(w.Write(1, 0, "{}"), std::invalid_argument);
}

TEST(McapWriter, NeverReplacesADeviceAndWritesThroughASymlink) {
  EXPECT_THROW(Writer("/dev/null"), InputError);
  EXPECT_TRUE(std::filesystem::is_character_file("/dev/null"));
  const std::string dir = ::testing::TempDir();
  const std::string target = dir + "mcap_link_target.mcap", link = dir + "mcap_link.mcap";
  std::filesystem::remove(link);
  std::filesystem::remove(target);
  std::ofstream(target) << "old";
  std::filesystem::create_symlink(target, link);
  Writer w(link);
  w.Close();
  EXPECT_TRUE(std::filesystem::is_symlink(link));
  EXPECT_EQ(ReadMcapFile(target).messages.size(), 0u);
}

TEST(McapReader, NamesTheOffsetOfACorruption) {
  const std::string path = ::testing::TempDir() + "mcap_corrupt.mcap";
  const std::string good = WriteSample(path, Compression::kNone);
  // A flipped byte inside the first chunk's records: the chunk CRC catches it.
  std::string bad = good;
  const std::size_t at = good.find(R"({"i":5)");
  ASSERT_NE(at, std::string::npos);
  bad[at + 5] = '6';
  try {
    ParseMcap(bad, "bad.mcap");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.mcap: offset "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("uncompressed_crc"), std::string::npos) << e.what();
  }
  // A truncated file loses its closing magic.
  EXPECT_THROW(ParseMcap(good.substr(0, good.size() - 1), "cut.mcap"), InputError);
  // A changed byte in the summary breaks the summary CRC.
  std::string summary = good;
  summary[summary.size() - 8 - 29 - 30] ^= 0x01;
  EXPECT_THROW(ParseMcap(summary, "summary.mcap"), InputError);
  EXPECT_NO_THROW(ParseMcap(good, "good.mcap"));
}

}  // namespace
}  // namespace dsloc::mcap
