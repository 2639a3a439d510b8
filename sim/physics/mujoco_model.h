#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

/// The one place MuJoCo models are loaded. A MujocoModel owns an mjModel and its mjData (RAII,
/// move-only). Loading errors become MujocoError naming the file and carrying MuJoCo's message;
/// MuJoCo warnings go to the log (stderr, prefixed "[mujoco warning]"), and a MuJoCo fatal
/// error becomes a MujocoError instead of ending the process.
namespace dve {

class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class MujocoModel {
 public:
  /// Loads one MJCF file.
  static MujocoModel FromFile(const std::string& path);

  /// Loads MJCF text (tests use tiny inline models). `label` names it in messages; included
  /// files and assets must be given by absolute path.
  static MujocoModel FromXmlText(const std::string& xml, const std::string& label);

  /// Combines several complete MJCF files (each with its own <mujoco> root, for example a world
  /// and a vehicle) into one model, as if each were <include>d in order into an empty model.
  /// Names must be unique across the files. A file that is missing or does not load on its own
  /// is reported by name with MuJoCo's message.
  static MujocoModel Compose(const std::vector<std::string>& paths);

  MujocoModel(MujocoModel&&) noexcept = default;
  MujocoModel& operator=(MujocoModel&&) noexcept = default;

  mjModel* model() { return model_.get(); }
  const mjModel* model() const { return model_.get(); }
  mjData* data() { return data_.get(); }
  const mjData* data() const { return data_.get(); }
  /// What was loaded, for messages: the file name(s) or the label.
  const std::string& source() const { return source_; }

  /// Id of a named element of `type` (mjOBJ_BODY, ...); throws MujocoError naming the missing
  /// element and the source when there is none.
  int RequireId(mjtObj type, const std::string& name) const;

 private:
  struct ModelDeleter {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
  };
  struct DataDeleter {
    void operator()(mjData* d) const { mj_deleteData(d); }
  };
  MujocoModel(mjModel* model, std::string source);

  std::unique_ptr<mjModel, ModelDeleter> model_;
  std::unique_ptr<mjData, DataDeleter> data_;
  std::string source_;
};

/// Number of MuJoCo warnings logged by this process so far (tests check that one was logged).
int MujocoWarningCount();

}  // namespace dve
