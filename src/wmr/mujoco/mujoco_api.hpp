// MuJoCo's C functions that the MuJoCo plant calls, from libmujoco opened on
// first use (dlopen) rather than linked: a program built with the MuJoCo plant
// loads MuJoCo (and its libraries: libccd, lodepng, qhull, tinyxml2) only when
// a MuJoCo plant is created, so `--plant paper` and `--plant friction` start
// without it, and run where MuJoCo is not installed (docs/MUJOCO.md).
//
// The library is looked for as the dynamic loader would look for a linked one:
// its soname first (LD_LIBRARY_PATH, the loader's cache), then the file the
// build found (WMR_MUJOCO_LIBRARY). Its version must be the headers' (the
// structs mjModel and mjData are read directly): mj_version() == mjVERSION_HEADER.
// Internal to src/wmr/mujoco.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "wmr/io/error.hpp"

namespace wmr {
namespace mujoco {

struct MujocoApi {
  decltype(&::mj_version) version = nullptr;
  decltype(&::mj_defaultVFS) defaultVFS = nullptr;
  decltype(&::mj_makeEmptyFileVFS) makeEmptyFileVFS = nullptr;
  decltype(&::mj_findFileVFS) findFileVFS = nullptr;
  decltype(&::mj_deleteVFS) deleteVFS = nullptr;
  decltype(&::mj_loadXML) loadXML = nullptr;
  decltype(&::mj_deleteModel) deleteModel = nullptr;
  decltype(&::mj_makeData) makeData = nullptr;
  decltype(&::mj_copyData) copyData = nullptr;
  decltype(&::mj_resetData) resetData = nullptr;
  decltype(&::mj_deleteData) deleteData = nullptr;
  decltype(&::mj_name2id) name2id = nullptr;
  decltype(&::mj_forward) forward = nullptr;
  decltype(&::mj_step) step = nullptr;
  decltype(&::mj_contactForce) contactForce = nullptr;
  decltype(&::mju_rotVecQuat) rotVecQuat = nullptr;
};

/// The first of `files` that opens (dlopen, by name or path) and holds every
/// function of MujocoApi at the headers' version; else one error naming each
/// file tried and why it failed. A library once opened stays open.
Result<MujocoApi> open_mujoco(const std::vector<std::string>& files);

/// MuJoCo's functions, opened once per process (thread-safe) from this
/// build's library: the soname, then the path found at configure time.
/// The same pointer, or the same error, on every call.
Result<const MujocoApi*> mujoco_api();

/// The files mujoco_api() tries, in order.
std::vector<std::string> mujoco_library_files();

}  // namespace mujoco
}  // namespace wmr
