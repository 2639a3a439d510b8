#include "sim/physics/mujoco_model.h"

#include <atomic>
#include <cstring>
#include <filesystem>
#include <iostream>

namespace dve {
namespace {

std::atomic<int> warning_count{0};

void LogWarning(const char* message) {
  ++warning_count;
  std::cerr << "[mujoco warning] " << message << "\n";
}

// MuJoCo's default error handler ends the process; a library must not, so fatal errors become
// exceptions. The message is logged first in case the exception cannot unwind through C frames.
void ThrowError(const char* message) {
  std::cerr << "[mujoco error] " << message << "\n";
  throw MujocoError(std::string("MuJoCo error: ") + message);
}

void InstallHandlers() {
  mju_user_warning = LogWarning;
  mju_user_error = ThrowError;
}

std::string Trim(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

// A virtual file system holding one in-memory file. mjVFS is large (2 MB in 2.2.2): on the heap.
class SingleFileVfs {
 public:
  SingleFileVfs(const std::string& name, const std::string& text) : vfs_(new mjVFS) {
    mj_defaultVFS(vfs_.get());
    if (mj_makeEmptyFileVFS(vfs_.get(), name.c_str(), static_cast<int>(text.size())) != 0) {
      throw MujocoError("cannot create the in-memory MJCF file '" + name + "'");
    }
    const int index = mj_findFileVFS(vfs_.get(), name.c_str());
    std::memcpy(vfs_->filedata[index], text.data(), text.size());
  }
  ~SingleFileVfs() { mj_deleteVFS(vfs_.get()); }
  SingleFileVfs(const SingleFileVfs&) = delete;
  SingleFileVfs& operator=(const SingleFileVfs&) = delete;
  const mjVFS* get() const { return vfs_.get(); }

 private:
  std::unique_ptr<mjVFS> vfs_;
};

// Loads `name` from `vfs` (or from disk when vfs is null); returns null and fills `error`.
mjModel* TryLoad(const std::string& name, const mjVFS* vfs, std::string& error) {
  InstallHandlers();
  char buffer[2048] = {0};
  mjModel* model = mj_loadXML(name.c_str(), vfs, buffer, sizeof buffer);
  if (model == nullptr) error = Trim(buffer);
  return model;
}

void RequireFileExists(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw MujocoError("model file '" + path + "' not found (working directory " +
                      std::filesystem::current_path().string() + ")");
  }
}

}  // namespace

MujocoModel::MujocoModel(mjModel* model, std::string source)
    : model_(model), data_(mj_makeData(model)), source_(std::move(source)) {
  if (!data_) throw MujocoError("cannot allocate mjData for " + source_);
  mj_forward(model_.get(), data_.get());
}

MujocoModel MujocoModel::FromFile(const std::string& path) {
  RequireFileExists(path);
  std::string error;
  mjModel* model = TryLoad(path, nullptr, error);
  if (model == nullptr) {
    throw MujocoError("cannot load model file '" + path + "': " + error);
  }
  return MujocoModel(model, path);
}

MujocoModel MujocoModel::FromXmlText(const std::string& xml, const std::string& label) {
  const SingleFileVfs vfs("inline_model.xml", xml);
  std::string error;
  mjModel* model = TryLoad("inline_model.xml", vfs.get(), error);
  if (model == nullptr) throw MujocoError("cannot load model '" + label + "': " + error);
  return MujocoModel(model, label);
}

MujocoModel MujocoModel::Compose(const std::vector<std::string>& paths) {
  if (paths.empty()) throw MujocoError("no model files to compose");
  std::string xml = "<mujoco model=\"composed\">\n";
  std::string source;
  for (const std::string& path : paths) {
    RequireFileExists(path);
    if (path.find_first_of("\"<>&") != std::string::npos) {
      throw MujocoError("model file path '" + path + "' holds a character MJCF cannot quote");
    }
    const std::string absolute = std::filesystem::absolute(path).lexically_normal().string();
    xml += "  <include file=\"" + absolute + "\"/>\n";
    source += (source.empty() ? "" : " + ") + path;
  }
  xml += "</mujoco>\n";

  const SingleFileVfs vfs("composed_model.xml", xml);
  std::string error;
  mjModel* model = TryLoad("composed_model.xml", vfs.get(), error);
  if (model != nullptr) return MujocoModel(model, source);

  // Name the file at fault: the first one that does not load on its own.
  for (const std::string& path : paths) {
    std::string file_error;
    mjModel* alone = TryLoad(path, nullptr, file_error);
    if (alone == nullptr) {
      throw MujocoError("cannot load model file '" + path + "': " + file_error);
    }
    mj_deleteModel(alone);
  }
  throw MujocoError("model files " + source + " load one by one but not together: " + error);
}

int MujocoModel::RequireId(mjtObj type, const std::string& name) const {
  const int id = mj_name2id(model_.get(), type, name.c_str());
  if (id < 0) {
    throw MujocoError(std::string("model ") + source_ + " has no " + mju_type2Str(type) +
                      " named '" + name + "'");
  }
  return id;
}

int MujocoWarningCount() { return warning_count.load(); }

}  // namespace dve
