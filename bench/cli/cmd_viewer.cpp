// `skillseq viewer`: turns an episode file into one self-contained HTML page
// (three.js, the viewer and the episode inlined; opens from file://, no network).
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include <CLI/CLI.hpp>

#include "bench/cli/commands.h"
#include "bench/record/episode_schema.h"
#include "world/error.h"

#ifndef SKILLSEQ_VIEWER_BUNDLE_PATH
#define SKILLSEQ_VIEWER_BUNDLE_PATH ""
#endif

namespace skillseq::bench {
namespace {

std::string readFile(const std::string& path, const std::string& what) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw Error("cannot read " + what + " '" + path + "'");
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

void replaceAll(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
}

/// The bundle's path: $SKILLSEQ_VIEWER_BUNDLE, else the one the build wrote.
std::string bundlePath() {
  if (const char* env = std::getenv("SKILLSEQ_VIEWER_BUNDLE"); env && *env) return env;
  return SKILLSEQ_VIEWER_BUNDLE_PATH;
}

void runViewer(const std::string& episode_path, const std::string& out_path) {
  std::string episode = readFile(episode_path, "episode file");
  // The whole schema, before anything is written: a bad file names its first bad field.
  validateEpisode(episode, episode_path);

  const std::string bundle_path = bundlePath();
  std::ifstream probe(bundle_path);
  if (bundle_path.empty() || !probe)
    throw Error("viewer bundle not found at '" + bundle_path +
                "'; build it with `make deps` then `cmake --build BUILD_DIR` (needs node and npm), "
                "or point SKILLSEQ_VIEWER_BUNDLE at a viewer.bundle.js");
  std::string bundle = readFile(bundle_path, "viewer bundle");

  // Inlined text must not end its <script> early: '<' in the JSON becomes
  // \u003c (same JSON value), and the bundle's "</script" becomes "<\/script".
  replaceAll(episode, "<", "\\u003c");
  for (std::size_t at = lower(bundle).find("</script"); at != std::string::npos;
       at = lower(bundle).find("</script", at + 2))
    bundle.replace(at, 2, "<\\/");
  if (const std::string l = lower(bundle); l.find("<!--") != std::string::npos || l.find("<script") != std::string::npos)
    throw Error("viewer bundle '" + bundle_path + "' contains '<!--' or '<script' and cannot be inlined");

  std::ofstream out(out_path, std::ios::binary);
  if (!out) throw Error("cannot write '" + out_path + "'");
  out << "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
         "<title>skillseq episode</title>\n</head>\n<body>\n"
         "<script id=\"episode-data\" type=\"application/json\">\n"
      << episode << "</script>\n<script>\n"
      << bundle << "\n</script>\n</body>\n</html>\n";
  if (!out) throw Error("cannot write '" + out_path + "'");
  std::printf("wrote %s (%zu kB: episode %zu kB, viewer %zu kB)\n", out_path.c_str(),
              (episode.size() + bundle.size()) / 1024, episode.size() / 1024, bundle.size() / 1024);
}

}  // namespace

void addViewerCommands(CLI::App& app) {
  struct Options {
    std::string episode;
    std::string out = "episode.html";
  };
  auto o = std::make_shared<Options>();
  CLI::App* viewer = app.add_subcommand(
      "viewer", "Write a self-contained HTML replay page for an episode file (open it in a browser)");
  viewer->add_option("episode", o->episode, "Episode file from `skillseq record`")->required();
  viewer->add_option("--out", o->out, "HTML page to write")->capture_default_str();
  viewer->callback([o] { runViewer(o->episode, o->out); });
}

}  // namespace skillseq::bench
