#include "wmr/mujoco/mujoco_api.hpp"

#include <dlfcn.h>

#include <string>
#include <vector>

namespace wmr {
namespace mujoco {
namespace {

/// Symbol `name` of `lib` into `f`, or false.
template <class F>
bool bind(void* lib, const char* name, F& f) {
  void* const sym = dlsym(lib, name);
  f = reinterpret_cast<F>(sym);
  return sym != nullptr;
}

/// Every function of MujocoApi from `lib`, or the name of the first one missing.
std::string bind_all(void* lib, MujocoApi& a) {
#define WMR_MJ_BIND(field, symbol) \
  if (!bind(lib, #symbol, a.field)) return #symbol
  WMR_MJ_BIND(version, mj_version);
  WMR_MJ_BIND(defaultVFS, mj_defaultVFS);
  WMR_MJ_BIND(makeEmptyFileVFS, mj_makeEmptyFileVFS);
  WMR_MJ_BIND(findFileVFS, mj_findFileVFS);
  WMR_MJ_BIND(deleteVFS, mj_deleteVFS);
  WMR_MJ_BIND(loadXML, mj_loadXML);
  WMR_MJ_BIND(deleteModel, mj_deleteModel);
  WMR_MJ_BIND(makeData, mj_makeData);
  WMR_MJ_BIND(copyData, mj_copyData);
  WMR_MJ_BIND(resetData, mj_resetData);
  WMR_MJ_BIND(deleteData, mj_deleteData);
  WMR_MJ_BIND(name2id, mj_name2id);
  WMR_MJ_BIND(forward, mj_forward);
  WMR_MJ_BIND(step, mj_step);
  WMR_MJ_BIND(contactForce, mj_contactForce);
  WMR_MJ_BIND(rotVecQuat, mju_rotVecQuat);
#undef WMR_MJ_BIND
  return "";
}

}  // namespace

Result<MujocoApi> open_mujoco(const std::vector<std::string>& files) {
  std::string tried;
  for (const std::string& f : files) {
    if (f.empty()) continue;
    if (!tried.empty()) tried += "; ";
    dlerror();  // clear
    void* const lib = dlopen(f.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
      const char* why = dlerror();
      tried += why ? why : (f + ": cannot be opened");
      continue;
    }
    MujocoApi a;
    if (const std::string missing = bind_all(lib, a); !missing.empty()) {
      tried += f + " has no " + missing;
      dlclose(lib);
      continue;
    }
    if (a.version() != mjVERSION_HEADER) {
      tried += f + " is MuJoCo version " + std::to_string(a.version()) + ", this build's headers are " +
               std::to_string(mjVERSION_HEADER);
      dlclose(lib);
      continue;
    }
    return a;  // stays open for the process
  }
  if (tried.empty()) tried = "no library file given";
  return Error(
      "MuJoCo's library could not be loaded (the MuJoCo plant needs it; on Debian: apt-get install libmujoco-dev, "
      "or only its runtime package): " +
      tried);
}

std::vector<std::string> mujoco_library_files() {
  std::vector<std::string> files;
  for (const char* f : {
#ifdef WMR_MUJOCO_SONAME
           WMR_MUJOCO_SONAME,
#endif
#ifdef WMR_MUJOCO_LIBRARY
           WMR_MUJOCO_LIBRARY,
#endif
           ""})
    if (*f != '\0') files.emplace_back(f);  // an imported target without a soname gives ""
  return files;
}

Result<const MujocoApi*> mujoco_api() {
  // Once, thread-safe; never destroyed (as the library is never closed): a plant destroyed
  // during static destruction or by a thread still running at exit finds it intact.
  static const Result<MujocoApi>* const api = new Result<MujocoApi>(open_mujoco(mujoco_library_files()));
  if (!api->ok()) return api->error();
  return &api->value();
}

}  // namespace mujoco
}  // namespace wmr
