// The docs and the comments name files, folders and sections of the tree ("widgets/common/
// model_text.h", "docs/model.md section 5.4"); a move or a renumbering leaves them pointing at
// nothing, and no compiler notices. This suite checks every path-looking token of the docs, the
// build files and scripts, and the comments and strings of the code against the source tree, and
// every section a text cites against the headings of the doc it names.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace ballcloth::docs {
namespace {

namespace fs = std::filesystem;

struct Tree {
  std::set<std::string> files;  // relative to the source root, '/'-separated
  std::set<std::string> dirs;
};

// A piece of text to check: the file it is in, its 1-based line and the text.
struct Piece {
  std::string file;
  int line = 0;
  std::string text;
};

// Top-level folders that are not sources: build trees, tools' caches, recorded sessions.
bool ignoredTopFolder(const std::string& name) {
  return name.rfind("build", 0) == 0 || name.front() == '.' || name == "out" || name == "sessions";
}

Tree sourceTree(const fs::path& root) {
  Tree t;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
       ++it) {
    const std::string rel = fs::relative(it->path(), root).generic_string();
    if (it.depth() == 0 && ignoredTopFolder(it->path().filename().string())) {
      if (it->is_directory()) it.disable_recursion_pending();
      continue;
    }
    if (it->is_directory()) {
      t.dirs.insert(rel);
    } else {
      t.files.insert(rel);
    }
  }
  return t;
}

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// fnmatch-style: '*' matches any run of characters, '/' included.
bool globMatch(const char* pattern, const char* text) {
  if (*pattern == '\0') return *text == '\0';
  if (*pattern == '*') {
    for (const char* t = text;; ++t) {
      if (globMatch(pattern + 1, t)) return true;
      if (*t == '\0') return false;
    }
  }
  return *text != '\0' && *pattern == *text && globMatch(pattern + 1, text + 1);
}

// "sweep_radius.{png,svg}" -> both names.
std::vector<std::string> expandBraces(const std::string& token) {
  const std::size_t open = token.find('{');
  const std::size_t close = open == std::string::npos ? open : token.find('}', open);
  if (close == std::string::npos) return {token};
  std::vector<std::string> out;
  std::stringstream alternatives(token.substr(open + 1, close - open - 1));
  for (std::string alt; std::getline(alternatives, alt, ',');) {
    for (std::string& e : expandBraces(token.substr(0, open) + alt + token.substr(close + 1))) {
      out.push_back(std::move(e));
    }
  }
  return out;
}

std::string normalized(const std::string& path) {
  return fs::path(path).lexically_normal().generic_string();
}

// Whether the token names something of the tree: from the root, from the folder of the file that
// names it, or as the tail of a path (the docs name files by file name or by their last folders).
bool inTree(const Tree& tree, const std::string& token, const std::string& here) {
  for (const std::string& name : expandBraces(token)) {
    const bool folder = endsWith(name, "/");
    const std::string bare = folder ? name.substr(0, name.size() - 1) : name;
    const std::string candidates[] = {bare, normalized(here + "/" + bare)};
    bool found = false;
    for (const std::string& c : candidates) {
      if (bare.find('*') != std::string::npos) {
        found = found || std::any_of(tree.files.begin(), tree.files.end(), [&](const auto& f) {
                  return globMatch(c.c_str(), f.c_str());
                });
      } else {
        found = found || (folder ? tree.dirs.count(c) > 0 : tree.files.count(c) > 0);
      }
    }
    if (!found) {
      const std::string tail = "*/" + bare;
      const auto& names = folder ? tree.dirs : tree.files;
      found = std::any_of(names.begin(), names.end(), [&](const std::string& f) {
        return bare.find('*') != std::string::npos ? globMatch(tail.c_str(), f.c_str())
                                                   : endsWith(f, "/" + bare);
      });
    }
    if (!found) return false;
  }
  return true;
}

// The comments and string literals of C++ source, each line of them a piece. #include lines are
// the compiler's to check.
std::vector<Piece> codePieces(const std::string& file, const std::string& text) {
  std::vector<Piece> out;
  const std::size_t n = text.size();
  int line = 1;
  const auto emit = [&](std::size_t from, std::size_t to) {
    std::size_t start = from;
    for (std::size_t k = from; k <= to; ++k) {
      if (k == to || text[k] == '\n') {
        out.push_back({file, line, text.substr(start, k - start)});
        if (k < to) ++line;
        start = k + 1;
      }
    }
  };
  for (std::size_t i = 0; i < n;) {
    if (text.compare(i, 2, "//") == 0) {
      const std::size_t end = std::min(text.find('\n', i), n);
      emit(i, end);
      i = end;
    } else if (text.compare(i, 2, "/*") == 0) {
      const std::size_t close = text.find("*/", i);
      const std::size_t end = close == std::string::npos ? n : close + 2;
      emit(i, end);
      i = end;
    } else if (text.compare(i, 3, "R\"(") == 0) {
      const std::size_t close = text.find(")\"", i);
      const std::size_t end = close == std::string::npos ? n : close + 2;
      emit(i, end);
      i = end;
    } else if (text[i] == '"' || text[i] == '\'') {
      const char quote = text[i];
      std::size_t j = i + 1;
      while (j < n && text[j] != quote && text[j] != '\n') j += text[j] == '\\' ? 2 : 1;
      if (quote == '"') out.push_back({file, line, text.substr(i + 1, std::min(j, n) - i - 1)});
      i = j + 1;
    } else if (text.compare(i, 8, "#include") == 0) {
      i = std::min(text.find('\n', i), n);
    } else {
      if (text[i] == '\n') ++line;
      ++i;
    }
  }
  return out;
}

std::vector<Piece> linePieces(const std::string& file, const std::string& text) {
  std::vector<Piece> out;
  std::stringstream lines(text);
  int n = 0;
  for (std::string l; std::getline(lines, l);) out.push_back({file, ++n, l});
  return out;
}

// The pieces of one file to check, with shell and CMake variables before a '/' taken out (they
// stand for a folder of the tree: what follows them is checked) and the others made globs.
std::vector<Piece> piecesOf(const std::string& file, const std::string& text) {
  std::vector<Piece> pieces;
  if (endsWith(file, ".h") || endsWith(file, ".cpp")) {
    pieces = codePieces(file, text);
  } else if (endsWith(file, ".ts")) {
    for (Piece& p : linePieces(file, text)) {
      if (p.text.find("<source>") != std::string::npos) pieces.push_back(std::move(p));
    }
  } else {
    pieces = linePieces(file, text);
  }
  static const std::regex kVariableFolder(R"(\$\{?\w+\}?/)");
  static const std::regex kVariable(R"(\$\{\w+\})");
  for (Piece& p : pieces) {
    if (p.text.find('$') == std::string::npos) continue;
    p.text = std::regex_replace(std::regex_replace(p.text, kVariableFolder, ""), kVariable, "*");
  }
  return pieces;
}

bool tokenChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) ||
         std::string_view("_+{}*,./-").find(c) != std::string_view::npos;
}

// What a token names: "file.ext", "dir/file.ext", "name.*", "dir/" (a folder of the tree's top
// folders), or nothing.
enum class TokenKind { kNone, kFile, kDataFile, kFolder };

const std::set<std::string>& sourceExtensions() {
  static const std::set<std::string> e = {"h",  "cpp", "md", "txt", "cmake",  "sh",
                                          "ts", "qrc", "in", "py",  "desktop"};
  return e;
}
const std::set<std::string>& dataExtensions() {
  static const std::set<std::string> e = {"json", "csv", "png", "svg", "deb", "qm"};
  return e;
}
const std::set<std::string>& topFolders() {
  static const std::set<std::string> t = {"app",  "model",   "device",       "widgets",   "tests",
                                          "docs", "scripts", "translations", "resources", "cmake"};
  return t;
}

TokenKind kindOf(const std::string& token) {
  if (token.empty() || token.front() == '/' || token.front() == '-') return TokenKind::kNone;
  if (endsWith(token, "/")) {
    return topFolders().count(token.substr(0, token.find('/'))) > 0 ? TokenKind::kFolder
                                                                    : TokenKind::kNone;
  }
  const std::string last =
      token.substr(token.rfind('/') == std::string::npos ? 0 : token.rfind('/') + 1);
  const std::size_t dot = last.rfind('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == last.size()) return TokenKind::kNone;
  const std::string ext = last.substr(dot + 1);
  if (ext == "*" || sourceExtensions().count(ext) > 0) return TokenKind::kFile;
  if (dataExtensions().count(ext) > 0 || (ext.front() == '{' && ext.back() == '}')) {
    return TokenKind::kDataFile;
  }
  return TokenKind::kNone;
}

// Path-looking tokens of a text: maximal runs of path characters, markdown emphasis and
// sentence punctuation taken off their ends.
std::vector<std::string> pathTokens(const std::string& text) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < text.size();) {
    if (!tokenChar(text[i])) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < text.size() && tokenChar(text[j])) ++j;
    std::string t = text.substr(i, j - i);
    i = j;
    while (t.rfind("**", 0) == 0) t.erase(0, 2);  // markdown bold; one '*' may start a glob
    while (endsWith(t, "**")) t.resize(t.size() - 2);
    while (!t.empty() && (t.back() == '.' || t.back() == ',')) t.pop_back();
    if (kindOf(t) != TokenKind::kNone) out.push_back(t);
  }
  return out;
}

// Placeholders the docs name as such, the header the build generates, and headers of other
// projects.
bool notOurs(const std::string& token) {
  static const std::set<std::string> kPlaceholders = {
      "layer/file.h", "model/x.cpp",    "tests/model/x_test.cpp",
      "snake_case.h", "snake_case.cpp", "ballcloth_version.h"};
  static const char* kThirdParty[] = {"gtest/",    "gmock/", "Eigen/", "CLI/",
                                      "nlohmann/", "ceres/", "build/", "vtk"};
  if (kPlaceholders.count(token) > 0) return true;
  return std::any_of(std::begin(kThirdParty), std::end(kThirdParty),
                     [&](const char* p) { return token.rfind(p, 0) == 0; });
}

// "file:line: token" for every token that names nothing of the tree.
std::vector<std::string> stalePaths(const Tree& tree, const std::vector<Piece>& pieces) {
  std::vector<std::string> stale;
  for (const Piece& p : pieces) {
    const std::string here = fs::path(p.file).parent_path().generic_string();
    for (const std::string& t : pathTokens(p.text)) {
      const TokenKind kind = kindOf(t);
      if (notOurs(t)) continue;
      // A data file is one of the tree's only when it is named from a top folder of the tree.
      if (kind == TokenKind::kDataFile &&
          (t.find('/') == std::string::npos || topFolders().count(t.substr(0, t.find('/'))) == 0)) {
        continue;
      }
      if (!inTree(tree, t, here)) {
        stale.push_back(p.file + ":" + std::to_string(p.line) + ": " + t);
      }
    }
  }
  return stale;
}

// The section numbers of a doc's headings ("## 5. ...", "### 5.4 ...").
std::set<std::string> sectionNumbers(const std::string& text) {
  static const std::regex kHeading(R"(^#+\s+(\d+(?:\.\d+)*)\.?\s)");
  std::set<std::string> out;
  for (const Piece& p : linePieces("", text)) {
    std::smatch m;
    if (std::regex_search(p.text, m, kHeading)) out.insert(m[1]);
  }
  return out;
}

std::vector<std::string> splitNumbers(const std::string& list) {
  static const std::regex kSeparator(R"(,\s*|\s+and\s+|\s*-\s*|\s+to\s+)");
  std::vector<std::string> out;
  for (std::sregex_token_iterator it(list.begin(), list.end(), kSeparator, -1), end; it != end;
       ++it) {
    if (it->length() > 0) out.push_back(*it);
  }
  return out;
}

// (doc, section) of every section a piece cites: "docs/model.md section 5.4", "model.md 12.3",
// "`docs/hardware.md` sections 3 and 5"; in a doc, a bare "section 6" cites the doc itself.
std::vector<std::pair<std::string, std::string>> citedSections(const Piece& p) {
  static const std::string kNumbers =
      R"((\d+(?:\.\d+)*(?:(?:,\s*|\s+and\s+|\s*-\s*|\s+to\s+)\d+(?:\.\d+)*)*))";
  static const std::regex kCite(R"((?:docs/)?((?:model|hardware|architecture|style)\.md)`?[,:]?\s+)"
                                R"((?:sections?\s+|§\s*)?)" +
                                kNumbers + R"((?![\d.]*\s*(?:mm|s|Hz|°|deg)))");
  static const std::regex kSelf(R"(sections?\s+)" + kNumbers + R"((?![\d.]*\s*(?:mm|s|Hz|°|deg)))");
  std::vector<std::pair<std::string, std::string>> out;
  if (p.text.find("section") == std::string::npos && p.text.find(".md") == std::string::npos) {
    return out;
  }
  std::vector<std::pair<long, long>> spans;
  for (std::sregex_iterator it(p.text.begin(), p.text.end(), kCite), end; it != end; ++it) {
    spans.emplace_back(it->position(), it->position() + it->length());
    for (const std::string& n : splitNumbers((*it)[2]))
      out.emplace_back("docs/" + (*it)[1].str(), n);
  }
  if (p.file.rfind("docs/", 0) != 0 || !endsWith(p.file, ".md")) return out;
  for (std::sregex_iterator it(p.text.begin(), p.text.end(), kSelf), end; it != end; ++it) {
    const long at = it->position();
    const char before = at > 0 ? p.text[at - 1] : ' ';
    if (std::isalnum(static_cast<unsigned char>(before)) || before == '.' || before == '`')
      continue;
    if (std::any_of(spans.begin(), spans.end(),
                    [&](const auto& s) { return s.first <= at && at < s.second; })) {
      continue;
    }
    static const std::regex kDocBefore(R"(\.md`?[,:]?\s*$)");
    if (std::regex_search(p.text.substr(std::max(0L, at - 40), std::min(at, 40L)), kDocBefore)) {
      continue;
    }
    for (const std::string& n : splitNumbers((*it)[1])) out.emplace_back(p.file, n);
  }
  return out;
}

std::vector<std::string> staleCitations(
    const std::map<std::string, std::set<std::string>>& headings,
    const std::vector<Piece>& pieces) {
  std::vector<std::string> stale;
  for (const Piece& p : pieces) {
    for (const auto& [doc, section] : citedSections(p)) {
      const auto h = headings.find(doc);
      if (h != headings.end() && h->second.count(section) == 0) {
        stale.push_back(p.file + ":" + std::to_string(p.line) + ": " + doc + " section " + section);
      }
    }
  }
  return stale;
}

std::string fileText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every text of the tree that names paths: docs, build files, scripts, code, translations.
std::vector<Piece> treePieces(const fs::path& root, const Tree& tree) {
  static const char* kTexts[] = {".h", ".cpp", ".md", ".txt", ".cmake", ".sh", ".in", ".ts"};
  std::vector<Piece> pieces;
  for (const std::string& f : tree.files) {
    // The fuzzers' inputs, and this suite, whose own examples name files that are not there.
    if (f.rfind("tests/fuzz/corpus/", 0) == 0 || f.rfind("tests/docs/", 0) == 0) continue;
    if (std::none_of(std::begin(kTexts), std::end(kTexts),
                     [&](const char* e) { return endsWith(f, e); })) {
      continue;
    }
    for (Piece& p : piecesOf(f, fileText(root / f))) pieces.push_back(std::move(p));
  }
  return pieces;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

TEST(DocReferences, TheCheckFindsAMovedFileAndAMissingSection) {
  Tree tree;
  tree.files = {"docs/model.md", "widgets/common/model_text.h", "widgets/view3d/cloth_scene.cpp",
                "tests/support/bench_thread.h"};
  tree.dirs = {"docs", "widgets", "widgets/common", "widgets/view3d", "tests", "tests/support"};
  const std::vector<Piece> pieces = codePieces(
      "model/equilibrium_reason.h",
      "// worded by widgets/model_text.h, see widgets/common/model_text.h and\n"
      "// `cloth_scene.*`, widgets/view3d/, bench_thread_support.h (docs/model.md section 9).\n"
      "#include \"model/no_such_header.h\"\n"
      "const char* kFile = \"session.json\";  // written at run time: not the tree's\n");
  EXPECT_EQ(joined(stalePaths(tree, pieces)),
            "model/equilibrium_reason.h:1: widgets/model_text.h\n"
            "model/equilibrium_reason.h:2: bench_thread_support.h\n");
  const std::map<std::string, std::set<std::string>> headings = {
      {"docs/model.md", sectionNumbers("# Title\n## 1. One\n### 1.2 Sub\n## 2. Two\n")}};
  EXPECT_EQ(joined(staleCitations(headings, pieces)),
            "model/equilibrium_reason.h:2: docs/model.md section 9\n");
  const Piece self{"docs/model.md", 7,
                   "as in section 1.2, sections 2 and 3, 4 mm; docs/model.md 1"};
  EXPECT_EQ(joined(staleCitations(headings, {self})), "docs/model.md:7: docs/model.md section 3\n");
}

class TreeReferences : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = new fs::path(BALLCLOTH_SOURCE_DIR);
    tree_ = new Tree(sourceTree(*root_));
    pieces_ = new std::vector<Piece>(treePieces(*root_, *tree_));
  }
  static void TearDownTestSuite() {
    delete pieces_;
    delete tree_;
    delete root_;
  }
  static fs::path* root_;
  static Tree* tree_;
  static std::vector<Piece>* pieces_;
};
fs::path* TreeReferences::root_ = nullptr;
Tree* TreeReferences::tree_ = nullptr;
std::vector<Piece>* TreeReferences::pieces_ = nullptr;

TEST_F(TreeReferences, EveryPathTheDocsAndCommentsNameIsInTheTree) {
  ASSERT_TRUE(tree_->files.count("docs/model.md")) << "no source tree at " << *root_;
  ASSERT_GT(pieces_->size(), 1000U);
  EXPECT_EQ(joined(stalePaths(*tree_, *pieces_)), "");
}

TEST_F(TreeReferences, EverySectionTheDocsAndCommentsCiteExists) {
  std::map<std::string, std::set<std::string>> headings;
  for (const char* doc :
       {"docs/model.md", "docs/hardware.md", "docs/architecture.md", "docs/style.md"}) {
    headings[doc] = sectionNumbers(fileText(*root_ / doc));
    EXPECT_FALSE(headings[doc].empty()) << doc;
  }
  EXPECT_EQ(joined(staleCitations(headings, *pieces_)), "");
}

}  // namespace
}  // namespace ballcloth::docs
