// SPDX-License-Identifier: MIT
// Shading kernel (s.4.1): each ray's composited (K, alpha) into a pixel over the background, with
// depth-gradient shading over a three-row line buffer when it is on; with ray tracing (s.5.2) the
// weighted sum of a pixel's rays and, at each hit, the reflected and refracted rays. SystemC-free:
// the shading unit and the plain renderer call it.
#ifndef RV_MODEL_KERNELS_SHADING_KERNEL_H
#define RV_MODEL_KERNELS_SHADING_KERNEL_H

#include <cstdint>
#include <deque>
#include <vector>

#include "kernels/ray_batch.h"

namespace rv::kernel {

// What the shading unit's registers hold for a frame.
struct shading_config {
    bool depth_gradient = false;
    float background[3] = {0.0f, 0.0f, 0.0f};
    float ambient = 0.0f, diffuse = 0.0f;
    bool raytrace = false;
    rt::params rt;                       // ray tracing: the weighting (s.5.2)
    uint32_t dims[3] = {0, 0, 0};        // ray tracing: the volume, for the hit's surface
    double spacing[3] = {1.0, 1.0, 1.0}; // world units per voxel
};

// One image row as the line buffer holds it.
struct shaded_row {
    uint32_t first_pixel = 0;
    std::vector<eq::ka> composited;
    std::vector<eq::surface_point> points; // only with depth-gradient shading
};

// The frame's figures a batch adds (what the frame-done wire reports): its rays, and its samples
// with the cross-section's one per ray that has it.
inline void count_batch(const ray_batch& batch, uint64_t& rays, uint64_t& samples)
{
    for (const ray_record& ray : batch.rays) {
        samples += static_cast<uint64_t>(ray.slices.count) + (ray.section ? 1 : 0);
    }
    rays += batch.rays.size();
}

// The pixels of row `cur` (RGBA, 4 floats each) with its neighbour rows (either may be null).
void shade_row(const shading_config& c, const shaded_row* up, const shaded_row& cur,
               const shaded_row* down, std::vector<float>& rgba);

// The line buffer: without shading a row is written as it arrives; with depth-gradient shading
// row w is shaded when row w + 1 (its lower neighbour) has arrived, and the last row at the end of
// the frame. `emit(up, cur, down)` is called for each row that is ready, in order.
class line_buffer {
public:
    template <class Emit>
    void push(const shading_config& c, const ray_batch& batch, const Emit& emit)
    {
        if (!batch.rays.empty()) m_window.push_back(row_of(c, batch));
        if (!c.depth_gradient) {
            while (!m_window.empty()) {
                emit(nullptr, m_window.front(), nullptr);
                m_window.pop_front();
            }
        } else if (m_window.size() >= 2) {
            const size_t n = m_window.size();
            emit(n >= 3 ? &m_window[n - 3] : nullptr, m_window[n - 2], &m_window[n - 1]);
            if (n == 3) m_window.pop_front();
        }
        if (batch.last) {
            if (c.depth_gradient && !m_window.empty()) {
                const size_t n = m_window.size();
                emit(n >= 2 ? &m_window[n - 2] : nullptr, m_window[n - 1], nullptr);
            }
            m_window.clear();
        }
    }

    // Forgets the rows held (a new frame).
    void clear() { m_window.clear(); }

private:
    static shaded_row row_of(const shading_config& c, const ray_batch& batch);
    std::deque<shaded_row> m_window;
};

// Ray tracing: the pixel sums of the row whose generations are in flight.
struct trace_sums {
    uint32_t first_pixel = 0;
    std::vector<rt::pixel_sum> sums;
};

// A primary ray's surface (for the plain renderer's tests).
struct primary_hit {
    uint32_t pixel;
    rt::surface surface;
};

// One generation of a row's traced rays: each adds its weighted colour to its pixel's sum; at a
// hit the reflected and refracted rays go into batch.children (s.5.2). Returns true when the row
// is complete (no children), with its pixels' (K, A) in `row`. Primary hits go to `primary`
// when it is not null.
bool trace_generation(const shading_config& c, trace_sums& sums, ray_batch& batch, shaded_row& row,
                      std::vector<primary_hit>* primary = nullptr);

} // namespace rv::kernel

#endif
