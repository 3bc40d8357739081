// SPDX-License-Identifier: MIT
// The names of the driver's mode enums as scene files and reports spell them
// (docs/scene-format.md): one table per enum, read in both directions: name -> value when a scene
// is parsed, value -> name when a report or a CSV line is written. A table's order is the order its names are listed
// in messages ("\"x\" is not one of a, b, c").
#ifndef RV_HOST_MODE_NAMES_H
#define RV_HOST_MODE_NAMES_H

#include <array>
#include <cstddef>
#include <optional>
#include <string>

#include "revolver/revolver.h"

namespace rv::host {

template <typename E>
struct mode_name {
    const char* name;
    E value;
};

template <typename E, std::size_t N>
using mode_name_table = std::array<mode_name<E>, N>;

inline constexpr mode_name_table<rv_model, 2> k_model_names{{
    {"discrete", RV_DISCRETE},
    {"continuous", RV_CONTINUOUS},
}};

inline constexpr mode_name_table<rv_projection, 2> k_projection_names{{
    {"perspective", RV_PERSPECTIVE},
    {"parallel", RV_PARALLEL},
}};

// "interpolated" is the value mode under the paper's name for the continuous model; a value
// maps back to the first name it has. A scene sets "pre-integrated" through "datapath":
// {"classification": ...}, not "lut.index" (scene_volume.cpp).
inline constexpr mode_name_table<rv_lut_index, 4> k_lut_index_names{{
    {"value", RV_INDEX_VALUE},
    {"difference", RV_INDEX_DIFFERENCE},
    {"interpolated", RV_INDEX_VALUE},
    {"pre-integrated", RV_INDEX_PREINTEGRATED},
}};

inline constexpr mode_name_table<rv_precision, 4> k_precision_names{{
    {"float", RV_PRECISION_FLOAT},
    {"fixed8", RV_PRECISION_FIXED8},
    {"fixed12", RV_PRECISION_FIXED12},
    {"fixed16", RV_PRECISION_FIXED16},
}};

inline constexpr mode_name_table<rv_memory, 3> k_memory_names{{
    {"triple", RV_MEMORY_TRIPLE},
    {"skewed", RV_MEMORY_SKEWED},
    {"slices", RV_MEMORY_SLICES},
}};

inline constexpr mode_name_table<rv_sampling, 2> k_sampling_names{{
    {"principal-axis", RV_SAMPLING_PRINCIPAL},
    {"equal-step", RV_SAMPLING_EQUAL_STEP},
}};

inline constexpr mode_name_table<rv_dram_layout, 3> k_layout_names{{
    {"page-pairs", RV_LAYOUT_PAGE_PAIRS},
    {"random", RV_LAYOUT_RANDOM},
    {"page-row", RV_LAYOUT_PAGE_ROW},
}};

inline constexpr mode_name_table<rv_weighting, 2> k_weighting_names{{
    {"fresnel", RV_WEIGHT_FRESNEL},
    {"fixed", RV_WEIGHT_FIXED},
}};

inline constexpr mode_name_table<rv_normals, 2> k_normals_names{{
    {"parallel-rays", RV_NORMALS_PARALLEL_RAYS},
    {"gradient", RV_NORMALS_GRADIENT},
}};

// The first name of `value`; "?" if the table has none.
template <typename E, std::size_t N>
const char* name_of(const mode_name_table<E, N>& table, E value)
{
    for (const mode_name<E>& entry : table) {
        if (entry.value == value) return entry.name;
    }
    return "?";
}

// The value named `name`, if the table has that name.
template <typename E, std::size_t N>
std::optional<E> value_of(const mode_name_table<E, N>& table, const std::string& name)
{
    for (const mode_name<E>& entry : table) {
        if (name == entry.name) return entry.value;
    }
    return std::nullopt;
}

// The names in the table's order, as messages list them: "a, b, c".
template <typename E, std::size_t N>
std::string name_list(const mode_name_table<E, N>& table)
{
    std::string list;
    for (const mode_name<E>& entry : table) {
        list += (list.empty() ? "" : ", ") + std::string(entry.name);
    }
    return list;
}

} // namespace rv::host

#endif
