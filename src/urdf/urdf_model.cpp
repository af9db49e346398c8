// Parsing a URDF with urdfdom, with urdfdom's error messages captured into the exception.
//
// urdfdom reports why it rejects a description only through console_bridge's log (it returns a
// null model). While it parses, a capturing handler takes the error lines and forwards anything
// else to the handler that was installed before; parses are serialised by a mutex because
// console_bridge's handler is process-wide.

#include <algorithm>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include "urdf_model_impl.hpp"

namespace wrench_balancing::urdf {
namespace {

// Collects error lines while `capturing`; otherwise (and for lower levels) passes messages on.
// One instance for the process's lifetime: console_bridge keeps a pointer to the previous handler
// after restorePreviousOutputHandler(), so the handler must never dangle.
class ErrorCapture final : public console_bridge::OutputHandler {
 public:
  void begin(console_bridge::OutputHandler* previous) {
    previous_ = previous;
    errors_.clear();
    capturing_ = true;
  }
  std::string end() {
    capturing_ = false;
    return errors_;
  }
  void log(const std::string& text, console_bridge::LogLevel level, const char* filename,
           int line) override {
    if (capturing_ && level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      if (!errors_.empty()) errors_ += "; ";
      errors_ += text;
    } else if (previous_ != nullptr && previous_ != this) {
      previous_->log(text, level, filename, line);
    }
  }

 private:
  console_bridge::OutputHandler* previous_ = nullptr;
  std::string errors_;
  bool capturing_ = false;
};

std::mutex& parse_mutex() {
  static std::mutex mutex;
  return mutex;
}

ErrorCapture& error_capture() {
  static ErrorCapture capture;
  return capture;
}

// urdfdom's parse with its error messages; model is null on failure.
struct ParseResult {
  ::urdf::ModelInterfaceSharedPtr model;
  std::string errors;
};

ParseResult parse_with_urdfdom(const std::string& xml) {
  const std::lock_guard<std::mutex> lock(parse_mutex());
  ErrorCapture& capture = error_capture();
  capture.begin(console_bridge::getOutputHandler());
  console_bridge::useOutputHandler(&capture);
  // Errors must reach the handler even if the application silenced console_bridge.
  const console_bridge::LogLevel level = console_bridge::getLogLevel();
  if (level > console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
    console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_ERROR);
  }
  ParseResult result;
  try {
    result.model = ::urdf::parseURDF(xml);
  } catch (const std::runtime_error& e) {
    // urdfdom 3.0 reports a few malformed attributes and trees by throwing rather than returning
    // null: urdf::ParseError and std::runtime_error (strToDouble, the version attribute), both
    // std::runtime_error. Bad input, reported as a parse error. Anything else (std::bad_alloc, a
    // logic error) is not about the file and propagates.
    result.model.reset();
    capture.log(e.what(), console_bridge::CONSOLE_BRIDGE_LOG_ERROR, __FILE__, __LINE__);
  }
  console_bridge::setLogLevel(level);
  console_bridge::restorePreviousOutputHandler();
  result.errors = capture.end();
  return result;
}

// urdfdom 3.0 accepts a link that is the child of two joints (the joint read last becomes its
// parent) and so a loop of links that never reaches the root: walking up from such a link never
// ends. Returns what is wrong ("" for a tree), naming the link and the joints.
std::string kinematic_loop(const ::urdf::ModelInterface& model) {
  std::map<std::string, std::string> parent_joint;  // child link -> the joint naming it
  for (const auto& [name, joint] : model.joints_) {
    if (!joint) continue;
    const auto [first, inserted] = parent_joint.emplace(joint->child_link_name, name);
    if (!inserted) {
      return "link '" + joint->child_link_name + "' is the child of two joints, '" + first->second +
             "' and '" + name + "': a robot description must be a tree (no kinematic loops)";
    }
  }
  const std::size_t links = model.links_.size();
  for (const auto& [name, link] : model.links_) {
    std::size_t depth = 0;
    for (::urdf::LinkConstSharedPtr l = link; l; l = l->getParent()) {
      if (++depth > links) {
        return "link '" + name + "' is on a kinematic loop: its parents never reach a root link";
      }
    }
  }
  return "";
}

// A model with a loop holds shared_ptr cycles (parent -> child links and joints); cut them so
// that the refused model is freed.
void cut_links(::urdf::ModelInterface& model) {
  for (auto& entry : model.links_) {
    if (!entry.second) continue;
    entry.second->child_links.clear();
    entry.second->child_joints.clear();
    entry.second->parent_joint.reset();
  }
}

}  // namespace

UrdfModel::UrdfModel(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}

UrdfModel UrdfModel::from_file(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    throw_invalid_argument("urdf::UrdfModel::from_file", "path", "'" + path + "'",
                           "cannot open the file");
  }
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) {
    throw_invalid_argument("urdf::UrdfModel::from_file", "path", "'" + path + "'",
                           "cannot read the file");
  }
  return from_string(text.str(), path);
}

UrdfModel UrdfModel::from_string(const std::string& xml, const std::string& source) {
  ParseResult parsed = parse_with_urdfdom(xml);
  if (!parsed.model) {
    throw_invalid_argument(
        "urdf::UrdfModel", "source", "'" + source + "'",
        "urdfdom cannot parse this robot description: " +
            (parsed.errors.empty() ? std::string("(no message)") : parsed.errors));
  }
  const std::string loop = kinematic_loop(*parsed.model);
  if (!loop.empty()) {
    cut_links(*parsed.model);
    throw_invalid_argument("urdf::UrdfModel", "source", "'" + source + "'", loop);
  }
  const ::urdf::LinkConstSharedPtr root = parsed.model->getRoot();
  if (!root) {  // urdfdom already refuses this; kept as a guard for other versions
    throw_invalid_argument("urdf::UrdfModel", "source", "'" + source + "'",
                           "the robot description has no root link");
  }
  auto impl = std::make_shared<Impl>();
  impl->model = std::move(parsed.model);
  impl->source = source;
  impl->root_link = root->name;
  return UrdfModel(std::move(impl));
}

const std::string& UrdfModel::name() const noexcept { return impl_->model->getName(); }
const std::string& UrdfModel::source() const noexcept { return impl_->source; }
const std::string& UrdfModel::root_link() const noexcept { return impl_->root_link; }

bool UrdfModel::has_link(const std::string& link) const {
  return impl_->model->getLink(link) != nullptr;
}

std::vector<std::string> UrdfModel::link_names() const {
  std::vector<std::string> names;
  names.reserve(impl_->model->links_.size());
  for (const auto& entry : impl_->model->links_) names.push_back(entry.first);
  std::sort(names.begin(), names.end());
  return names;
}

ChainDescription load_chain(const std::string& path, const std::string& base_link,
                            const std::string& tip_link, const ChainOptions& options) {
  return UrdfModel::from_file(path).chain(base_link, tip_link, options);
}

}  // namespace wrench_balancing::urdf
