// SPDX-License-Identifier: MIT
// VMU triple storage (s.4.2.2): voxel (p, q, r) lands in node p's X bank, node q's Y bank and node
// r's Z bank; each node allocates only the banks the volume needs.
// Uploads through the driver on the whole platform; the nodes alone: model/vmu_array_test.cpp.
#include <gtest/gtest.h>

#include "support/vp_device.h"

namespace {

using rv::test::vp_device;

uint32_t voxel_at(const std::vector<uint8_t>& bank, size_t index, unsigned bytes)
{
    return bytes == 2 ? static_cast<uint32_t>(bank[2 * index] | (bank[2 * index + 1] << 8))
                      : bank[index];
}

void check_triple_storage(vp_device& d, uint32_t nx, uint32_t ny, uint32_t nz, unsigned bytes,
                          const std::vector<uint8_t>& volume)
{
    auto source = [&](uint32_t x, uint32_t y, uint32_t z) {
        return voxel_at(volume, x + static_cast<size_t>(nx) * (y + static_cast<size_t>(ny) * z),
                        bytes);
    };
    size_t checked = 0;
    for (uint32_t p = 0; p < nx; ++p) { // X bank of node p: slice x = p, (y, z) at y + ny z
        auto bank = d.debug_read(RV_VMU_NODE_BASE(p) + RV_VMU_BANK_X_OFFSET, ny * nz * bytes);
        for (uint32_t z = 0; z < nz; ++z)
            for (uint32_t y = 0; y < ny; ++y, ++checked)
                ASSERT_EQ(voxel_at(bank, y + static_cast<size_t>(ny) * z, bytes), source(p, y, z))
                    << "X bank of node " << p << " at y=" << y << " z=" << z;
    }
    for (uint32_t q = 0; q < ny; ++q) { // Y bank of node q: slice y = q, (x, z) at x + nx z
        auto bank = d.debug_read(RV_VMU_NODE_BASE(q) + RV_VMU_BANK_Y_OFFSET, nx * nz * bytes);
        for (uint32_t z = 0; z < nz; ++z)
            for (uint32_t x = 0; x < nx; ++x, ++checked)
                ASSERT_EQ(voxel_at(bank, x + static_cast<size_t>(nx) * z, bytes), source(x, q, z))
                    << "Y bank of node " << q << " at x=" << x << " z=" << z;
    }
    for (uint32_t r = 0; r < nz; ++r) { // Z bank of node r: slice z = r, (x, y) at x + nx y
        auto bank = d.debug_read(RV_VMU_NODE_BASE(r) + RV_VMU_BANK_Z_OFFSET, nx * ny * bytes);
        for (uint32_t y = 0; y < ny; ++y)
            for (uint32_t x = 0; x < nx; ++x, ++checked)
                ASSERT_EQ(voxel_at(bank, x + static_cast<size_t>(nx) * y, bytes), source(x, y, r))
                    << "Z bank of node " << r << " at x=" << x << " y=" << y;
    }
    EXPECT_EQ(checked, 3u * nx * ny * nz);
}

TEST(VmuNode, Random16BitVolumeIsInAllThreeBanksOfEveryNode)
{
    vp_device d;
    const uint32_t nx = 37, ny = 19, nz = 23;
    auto volume = rv::test::random_voxels(static_cast<size_t>(nx) * ny * nz, 2, 20261212);
    const rv_volume_desc desc{nx, ny, nz, RV_VOXEL_U16};
    ASSERT_EQ(rv_upload_volume(d.dev(), &desc, volume.data(), volume.size()), RV_OK);
    check_triple_storage(d, nx, ny, nz, 2, volume);
}

TEST(VmuNode, EightBitNonCubicVolumeIsStoredThreeTimes)
{
    vp_device d;
    const uint32_t nx = 5, ny = 64, nz = 3;
    auto volume = rv::test::random_voxels(static_cast<size_t>(nx) * ny * nz, 1, 7);
    const rv_volume_desc desc{nx, ny, nz, RV_VOXEL_U8};
    ASSERT_EQ(rv_upload_volume(d.dev(), &desc, volume.data(), volume.size()), RV_OK);
    check_triple_storage(d, nx, ny, nz, 1, volume);
}

TEST(VmuNode, AllocatesOnlyTheBanksTheVolumeNeeds)
{
    vp_device d;
    const uint32_t nx = 8, ny = 3, nz = 5;
    auto volume = rv::test::random_voxels(nx * ny * nz, 1, 1);
    const rv_volume_desc desc{nx, ny, nz, RV_VOXEL_U8};
    ASSERT_EQ(rv_upload_volume(d.dev(), &desc, volume.data(), volume.size()), RV_OK);
    for (unsigned i = 0; i < d.machine().nodes.size(); ++i) {
        const rv::vmu_node& n = d.machine().nodes[i];
        EXPECT_EQ(n.bank_bytes(rv::axis_x), i < nx ? size_t{ny} * nz : 0u) << "node " << i;
        EXPECT_EQ(n.bank_bytes(rv::axis_y), i < ny ? size_t{nx} * nz : 0u) << "node " << i;
        EXPECT_EQ(n.bank_bytes(rv::axis_z), i < nz ? size_t{nx} * ny : 0u) << "node " << i;
    }
    // A smaller volume afterwards frees what the larger one held.
    const rv_volume_desc small{2, 2, 2, RV_VOXEL_U16};
    std::vector<uint8_t> tiny(16, 0xAB);
    ASSERT_EQ(rv_upload_volume(d.dev(), &small, tiny.data(), tiny.size()), RV_OK);
    for (unsigned i = 2; i < 8; ++i) {
        EXPECT_EQ(d.machine().nodes[i].bank_bytes(rv::axis_x), 0u) << "node " << i;
    }
    EXPECT_EQ(d.machine().nodes[1].bank_bytes(rv::axis_z), 8u);
}

TEST(VmuNode, BankAccessBeyondTheVolumeIsAnAddressError)
{
    vp_device d;
    std::vector<uint8_t> v(8, 1);
    const rv_volume_desc desc{2, 2, 2, RV_VOXEL_U8};
    ASSERT_EQ(rv_upload_volume(d.dev(), &desc, v.data(), v.size()), RV_OK);
    uint8_t buf[8];
    EXPECT_EQ(d.machine().debug_access(tlm::TLM_READ_COMMAND,
                                       RV_VMU_NODE_BASE(0) + RV_VMU_BANK_X_OFFSET, buf, 4),
              4u);
    EXPECT_EQ(d.machine().debug_access(tlm::TLM_READ_COMMAND,
                                       RV_VMU_NODE_BASE(0) + RV_VMU_BANK_X_OFFSET, buf, 5),
              0u);
    EXPECT_EQ(d.machine().debug_access(tlm::TLM_READ_COMMAND,
                                       RV_VMU_NODE_BASE(2) + RV_VMU_BANK_X_OFFSET, buf, 1),
              0u)
        << "node 2 holds no x slice of a 2-wide volume";
    uint32_t status = 0;
    ASSERT_EQ(d.machine().debug_access(tlm::TLM_READ_COMMAND,
                                       RV_VMU_NODE_BASE(1) + RV_VMU_BANK_STATUS, &status, 4),
              4u);
    EXPECT_EQ(status, RV_VMU_BANK_X_PRESENT | RV_VMU_BANK_Y_PRESENT | RV_VMU_BANK_Z_PRESENT);
}

} // namespace
