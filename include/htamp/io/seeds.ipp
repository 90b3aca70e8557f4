#pragma once
// The definitions of io/seeds.hpp's HTAMP_DECL functions (config.hpp: inline through the
// header, or compiled once by src/io.cpp).
#include "htamp/io/seeds.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace htamp::io {

HTAMP_DECL std::string seeds_to_json(const ik::SeedStore& store) {
  nlohmann::json j;
  j["format"] = seeds_format;
  j["seeds"] = nlohmann::json::array();
  for (const ik::Seed& s : store.seeds())
    j["seeds"].push_back({{"name", s.name},
                          {"hand_frame", s.hand_frame},
                          {"q", std::vector<double>(s.q.data(), s.q.data() + s.q.size())}});
  return j.dump(1);
}

HTAMP_DECL void save_seeds(const ik::SeedStore& store, const std::string& path) {
  std::ofstream out(path, std::ios::trunc);
  if (!out) throw SeedFileError(path, "cannot open for writing");
  out << seeds_to_json(store) << '\n';
  if (!out) throw SeedFileError(path, "write failed");
}

HTAMP_DECL ik::SeedStore parse_seeds(const std::string& text, const std::string& path, Index expected_nq) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw SeedFileError(path, std::string("not valid JSON (") + e.what() + ")");
  }
  if (!j.is_object()) throw SeedFileError(path, "the top level is not an object");
  if (!j.contains("format") || !j["format"].is_string() || j["format"].get<std::string>() != seeds_format)
    throw SeedFileError(path, "\"format\" is not \"" + std::string(seeds_format) + "\"");
  if (!j.contains("seeds") || !j["seeds"].is_array()) throw SeedFileError(path, "no \"seeds\" array");
  ik::SeedStore store;
  Index nq = expected_nq;
  std::size_t k = 0;
  for (const auto& e : j["seeds"]) {
    const std::string where = "seed " + std::to_string(k++);
    if (!e.is_object()) throw SeedFileError(path, where + " is not an object");
    if (!e.contains("name") || !e["name"].is_string() || e["name"].get<std::string>().empty())
      throw SeedFileError(path, where + ": \"name\" missing or not a non-empty string");
    const std::string name = e["name"].get<std::string>();
    const std::string w = where + " ('" + name + "')";
    if (store.find(name)) throw SeedFileError(path, w + ": duplicate name");
    if (!e.contains("hand_frame") || !e["hand_frame"].is_string())
      throw SeedFileError(path, w + ": \"hand_frame\" missing or not a string");
    if (!e.contains("q") || !e["q"].is_array() || e["q"].empty())
      throw SeedFileError(path, w + ": \"q\" missing or not a non-empty array");
    const auto& qa = e["q"];
    VectorX q(static_cast<Index>(qa.size()));
    for (std::size_t i = 0; i < qa.size(); ++i) {
      if (!qa[i].is_number()) throw SeedFileError(path, w + ": q[" + std::to_string(i) + "] is not a number");
      q[static_cast<Index>(i)] = qa[i].get<double>();
      if (!std::isfinite(q[static_cast<Index>(i)]))
        throw SeedFileError(path, w + ": q[" + std::to_string(i) + "] is not finite");
    }
    if (nq < 0) nq = q.size();
    if (q.size() != nq)
      throw SeedFileError(path, w + ": q has " + std::to_string(q.size()) + " entries, expected " +
                                    std::to_string(nq));
    store.add({name, e["hand_frame"].get<std::string>(), std::move(q)});
  }
  return store;
}

HTAMP_DECL ik::SeedStore load_seeds(const std::string& path, Index expected_nq) {
  std::ifstream in(path);
  if (!in) throw SeedFileError(path, "cannot open for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_seeds(ss.str(), path, expected_nq);
}

}  // namespace htamp::io
