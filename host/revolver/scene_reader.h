// SPDX-License-Identifier: MIT
// What the scene parser's sources (scene.cpp, scene_volume.cpp, scene_camera.cpp) share and the
// rest of the host does not use: the JSON key reader, which names the key path in every message
// and refuses unknown keys, and the readers of the scene's sections.
#ifndef RV_HOST_SCENE_READER_H
#define RV_HOST_SCENE_READER_H

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <set>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "mode_names.h"
#include "scene.h"

namespace rv::host::scene_detail {

using nlohmann::json;

// Reads one JSON object, remembering the key path for messages and refusing unknown keys.
class reader {
public:
    reader(const json& node, std::string path, std::string origin)
        : m_node(node), m_path(std::move(path)), m_origin(std::move(origin))
    {
        if (!m_node.is_object()) fail("must be an object");
    }

    [[noreturn]] void fail(const std::string& what, const std::string& key = "") const
    {
        std::string where = m_path;
        if (!key.empty()) where += (where.empty() ? "" : ".") + key;
        throw scene_error(m_origin + ": " + (where.empty() ? "" : where + ": ") + what);
    }

    void allow(std::initializer_list<const char*> keys) const
    {
        const std::set<std::string> known(keys.begin(), keys.end());
        for (const auto& [key, value] : m_node.items()) {
            if (!known.count(key)) {
                std::string list;
                for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
                fail("unknown key (known here: " + list + ")", key);
            }
        }
    }

    bool has(const char* key) const { return m_node.contains(key); }
    const json& at(const char* key) const
    {
        if (!has(key)) fail("missing (required)", key);
        return m_node.at(key);
    }
    reader child(const char* key) const { return reader(at(key), sub(key), m_origin); }
    std::string sub(const std::string& key) const
    {
        return m_path.empty() ? key : m_path + "." + key;
    }

    double number(const char* key) const { return number_of(at(key), key); }
    double number(const char* key, double fallback) const
    {
        return has(key) ? number(key) : fallback;
    }
    double number_of(const json& v, const std::string& key) const
    {
        if (!v.is_number()) fail("must be a number", key);
        const double d = v.get<double>();
        if (!std::isfinite(d)) fail("must be a finite number", key);
        // Every value goes to the machine as a float32 (its registers, the LUT's entries): one
        // beyond float's range would reach the driver as infinity, refused there after the
        // upload and without the key (issue: validate where values enter).
        if (std::fabs(d) > std::numeric_limits<float>::max())
            fail("must be within float's range (|x| <= 3.4e38), got " + json(d).dump(), key);
        return d;
    }
    uint32_t integer(const char* key, uint32_t lo, uint32_t hi) const
    {
        const json& v = at(key);
        if (!v.is_number_integer()) fail("must be an integer", key);
        const long long n = v.get<long long>();
        if (n < lo || n > hi) {
            fail("must be in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " +
                     std::to_string(n),
                 key);
        }
        return static_cast<uint32_t>(n);
    }
    std::string text(const char* key, std::initializer_list<const char*> choices) const
    {
        const json& v = at(key);
        if (!v.is_string()) fail("must be a string", key);
        const std::string s = v.get<std::string>();
        std::string list;
        for (const char* c : choices) {
            if (s == c) return s;
            list += (list.empty() ? "" : ", ") + std::string(c);
        }
        fail("\"" + s + "\" is not one of " + list, key);
    }
    // One of the table's names (as text(key, choices) checks one of the choices): the name
    // itself (name) or the value it stands for (choice).
    template <typename E, std::size_t N>
    std::string name(const char* key, const mode_name_table<E, N>& table) const
    {
        const std::string s = text(key);
        if (!value_of(table, s)) fail("\"" + s + "\" is not one of " + name_list(table), key);
        return s;
    }
    template <typename E, std::size_t N>
    E choice(const char* key, const mode_name_table<E, N>& table) const
    {
        return *value_of(table, name(key, table));
    }
    std::string text(const char* key) const
    {
        const json& v = at(key);
        if (!v.is_string()) fail("must be a string", key);
        return v.get<std::string>();
    }
    bool boolean(const char* key, bool fallback) const
    {
        if (!has(key)) return fallback;
        if (!m_node.at(key).is_boolean()) fail("must be true or false", key);
        return m_node.at(key).get<bool>();
    }
    std::array<double, 3> vec3(const char* key) const
    {
        const json& v = at(key);
        if (!v.is_array() || v.size() != 3) fail("must be an array of 3 numbers", key);
        std::array<double, 3> out{};
        for (int i = 0; i < 3; ++i)
            out[i] = number_of(v[i], std::string(key) + "[" + std::to_string(i) + "]");
        return out;
    }
    // Three sides in 1..max (the machine's node count unless a caller says otherwise).
    std::array<uint32_t, 3> dims(const char* key, uint32_t max = k_max_side) const
    {
        const json& v = at(key);
        if (!v.is_array() || v.size() != 3) fail("must be an array of 3 integers", key);
        std::array<uint32_t, 3> out{};
        for (int i = 0; i < 3; ++i) {
            if (!v[i].is_number_integer() || v[i].get<long long>() < 1 ||
                v[i].get<long long>() > max) {
                fail("sides must be integers in 1.." + std::to_string(max) +
                         (max == k_max_side ? " (the machine has 512 nodes)" : ""),
                     key);
            }
            out[i] = v[i].get<uint32_t>();
        }
        return out;
    }
    const json& node() const { return m_node; }
    const std::string& origin() const { return m_origin; }

private:
    const json& m_node;
    std::string m_path, m_origin;
};

// The sections of a scene (scene_volume.cpp: "volume" and "lut"; scene_camera.cpp: "camera",
// "raytrace" and the mode check).
void read_volume(const reader& r, const std::string& base_dir, scene& s);
void read_lut(const reader& r, scene& s, const std::string& base_dir);
// The LUT preset named at r's key (lut_presets.h); an unknown name fails listing them.
std::string preset_name(const reader& r, const char* key);
void read_camera(const reader& r, scene& s);
// "raytrace": the parameters of s.5 (what ray tracing cannot be combined with: check_mode).
void read_raytrace(const reader& top, scene& s);
// What the driver would refuse (what ray tracing cannot be combined with), refused here with the
// driver's reason under the scene's key.
void check_mode(const reader& top, const scene& s);
// The scene key of a field rv_check_mode names ("shading.depth_gradient", "mode", ...).
std::string scene_key(const std::string& field);

} // namespace rv::host::scene_detail

#endif
