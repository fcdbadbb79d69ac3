#pragma once
// Test support: the IGN 20-image block (micmac_ign_aerial_ucem3) as read by iso's MicMac/IGN readers,
// the GCP as a check point. Shared by ign_iso_test.cpp and ign_local_frame_test.cpp; skips (exit 77)
// when the shared data is absent.
#include <doctest/doctest.h>

#include <string>

#include "iso/io/micmac.hpp"
#include "tests/support/data.hpp"

namespace iso::test {

struct IgnBlock {
  io::IgnCamera camera;
  io::OpkList opk;
  method::ImageBlock block;
};

inline IgnBlock load_ign_block() {
  const std::string dir = "micmac_ign_aerial_ucem3/";
  auto cam = io::read_ign_camera_xml(ISO_REQUIRE_DATA(dir + "ExternalData/s07_UC_Eagle_M3_120.xml"));
  auto opk = io::read_ign_opk(ISO_REQUIRE_DATA(dir + "ExternalData/trajectograhie.opk"));
  auto set = io::read_mmvii_image_set(ISO_REQUIRE_DATA(dir + "ImAerien.xml"));
  auto ties = io::read_micmac_measurements(ISO_REQUIRE_DATA(dir + "ExternalData/Filtered_all_liaisons.mes"));
  auto app = io::read_micmac_ground_points(ISO_REQUIRE_DATA(dir + "ExternalData/Filtered_Terrain.APP"));
  auto mes = io::read_micmac_measurements(ISO_REQUIRE_DATA(dir + "ExternalData/Filtered_Terrain.MES"));
  REQUIRE((cam.ok() && opk.ok() && set.ok() && ties.ok() && app.ok() && mes.ok()));
  io::IgnBlockOptions bo;
  bo.gcp_role = method::PointRole::kCheck;
  auto block = io::to_image_block(*cam, *opk, *set, *ties, *app, *mes, bo);
  REQUIRE(block.ok());
  return {*cam, *opk, *block};
}

}  // namespace iso::test
