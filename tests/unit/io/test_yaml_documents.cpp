// parse_yaml_text parses a file once when its first document is provably its only one
// (io_detail::is_only_document) and counts the documents with a second parse otherwise. The
// proof is checked here against yaml-cpp's own count, on the bundled files and on many texts
// mutated from them: it may answer "count them" for a file of one document, never "only one"
// for a file of several.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "io/internal/yaml_reader.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/core/splitmix.hpp"

namespace uavdyn {
namespace {

namespace fs = std::filesystem;

/// yaml-cpp's own count of the documents in `text` (capped: some texts never end), -1 when it
/// throws.
int yaml_cpp_documents(const std::string& text) {
  try {
    return io_detail::count_documents(text, 50);
  } catch (const YAML::Exception&) {
    return -1;
  }
}

/// Whether the fast path would take `text` as one document (false when it does not parse).
bool fast_path_says_one(const std::string& text) {
  try {
    return io_detail::is_only_document(YAML::Load(text), text);
  } catch (const YAML::Exception&) {
    return false;
  }
}

/// The next number of a SplitMix64 sequence.
std::uint64_t next(std::uint64_t& state) {
  state += kSplitMixGamma;
  return splitmix64(state);
}

std::vector<std::string> bundled_yaml_texts() {
  std::vector<std::string> texts;
  for (const char* folder : {"data/airframes", "examples/aerosonde", "examples/nesc"}) {
    for (const auto& entry : fs::directory_iterator(fs::path(UAVDYN_SOURCE_DIR) / folder)) {
      if (entry.path().extension() == ".yaml") {
        std::ifstream in(entry.path());
        texts.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
      }
    }
  }
  return texts;
}

TEST(YamlDocuments, EveryBundledFileIsParsedOnce) {
  const std::vector<std::string> texts = bundled_yaml_texts();
  ASSERT_GT(texts.size(), 20U);
  for (const std::string& text : texts) {
    EXPECT_EQ(yaml_cpp_documents(text), 1);
    EXPECT_TRUE(fast_path_says_one(text)) << text.substr(0, 200);
  }
}

TEST(YamlDocuments, TextsThatMayHoldMoreDocumentsAreCounted) {
  for (const std::string text : {
           "a: 1\n---\nb: 2\n",             // a second document
           "---\na: 1\n",                   // a marker, even the first one
           "a: 1\n...\nb: 2\n",             // a document end, then a second one
           "a: 1\n%YAML 1.2\n---\nb: 2\n",  // a directive
           "  a: 1\nb: 2\n",                // a mapping at column 2, ended by the key at column 0
           "{a: 1}\nb: 2\n",                // a flow mapping
           "[1, 2]\n",                      // a sequence
           "- a\n- b\n",                    // a block sequence
           "scalar\n",                      // a scalar
           ",a\n",                          // yaml-cpp makes no progress on it
           "",                              // no document
       }) {
    EXPECT_FALSE(fast_path_says_one(text)) << text;
  }
  EXPECT_TRUE(fast_path_says_one("a: 1\nb: [1, 2]\nc: {d: 3}\n# --- a comment\n"));
  // A tag at column 0 belongs to the first key: the mapping is at column 0 and takes "b" too.
  EXPECT_TRUE(fast_path_says_one("!t a: 1\nb: 2\n"));
  EXPECT_EQ(yaml_cpp_documents("!t a: 1\nb: 2\n"), 1);
  EXPECT_EQ(YAML::Load("!t a: 1\nb: 2\n").size(), 2U);
}

TEST(YamlDocuments, MultipleDocumentsAreStillRefused) {
  try {
    io_detail::parse_yaml_text("a: 1\n...\nb: 2\n", "t.yaml");
    FAIL() << "two documents accepted";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "t.yaml: holds 2 YAML documents (separated by ---): expected one");
  }
}

// Mutations of the bundled files with YAML's indicators at random places: whenever the fast
// path says "one document", yaml-cpp must count exactly one.
TEST(YamlDocuments, TheFastPathNeverHidesASecondDocument) {
  const std::vector<std::string> texts = bundled_yaml_texts();
  const std::string alphabet[] = {"---", "...", "%", ",",   "]",   "}",  "[",   "{",   "- ", ": ", "? ", "\n", "\n\n",
                                  " ",   "  ",  "#", "!t ", "&a ", "*a", "|\n", ">\n", "\"", "'",  "\t", "\r"};
  std::uint64_t state = 0x5eed;
  int one = 0;
  int several = 0;
  for (int i = 0; i < 4000; ++i) {
    std::string text = texts[next(state) % texts.size()];
    const int edits = 1 + static_cast<int>(next(state) % 3);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = next(state) % (text.size() + 1);
      const std::size_t line = text.rfind('\n', at == 0 ? 0 : at - 1);
      const std::size_t where = next(state) % 2 == 0 ? at : (line == std::string::npos ? 0 : line + 1);
      text.insert(where, alphabet[next(state) % std::size(alphabet)]);
    }
    const int documents = yaml_cpp_documents(text);
    several += documents > 1 ? 1 : 0;
    if (fast_path_says_one(text)) {
      ++one;
      ASSERT_EQ(documents, 1) << "the fast path took as one document:\n" << text;
    }
  }
  // The mutations reach both sides of the question.
  EXPECT_GT(one, 400);
  EXPECT_GT(several, 100);
}

}  // namespace
}  // namespace uavdyn
