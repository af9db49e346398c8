#pragma once
/// @file
/// Robot Web Services client (RWS 1.0, RobotWare 6; docs/yumi_facts.md §4) on libcurl: HTTP with
/// digest authentication, the controller's session cookie kept between requests, form-encoded
/// POSTs, XHTML replies. Not real-time: every call blocks (bounded by the configured timeouts)
/// and allocates. Network outcomes are values (RwsResult), never exceptions. One client per
/// thread (it owns one connection).

#include <cstdint>
#include <memory>
#include <string>

namespace wrench_balancing::yumi {

/// Where and how to reach the controller.
struct RwsConfig {
  std::string host = "192.168.125.1";  ///< YuMi service port address
  std::uint16_t port = 80;
  std::string user = "Default User";
  std::string password = "robotics";  ///< the controller's factory default; change per cell
  double connect_timeout = 1.0;       ///< [s]
  double request_timeout = 2.0;       ///< whole request [s]
  int pulse_retries = 3;              ///< attempts per step of pulse_signal() (write or read-back)

  /// Throws std::invalid_argument naming the field ("<where>: <field> = <value>: <problem>"):
  /// host empty, port 0, a timeout not positive and finite, pulse_retries outside [1, 100].
  /// RwsClient calls it on construction.
  void validate(const std::string& where = "RwsConfig") const;
};

/// Outcome of one RWS operation.
struct RwsResult {
  bool ok = false;
  long http_status = 0;  ///< 0 when no HTTP reply arrived
  /// What failed, naming the request: "RWS POST /rw/iosystem/signals/EGM_START_JOINT?action=set:
  /// HTTP 403 ...", "RWS GET /rw/panel/opmode: connection refused to 192.168.125.1:80". Empty
  /// when ok.
  std::string message;
  /// The value read (opmode "AUTO", signal "1", RAPID symbol literal); empty for writes.
  std::string value;
  std::string body;  ///< the raw reply body
};

/// A Robot Web Services 1.0 session.
class RwsClient {
 public:
  /// Throws std::invalid_argument for a bad field (RwsConfig::validate()).
  explicit RwsClient(RwsConfig config);
  ~RwsClient();
  RwsClient(const RwsClient&) = delete;
  RwsClient& operator=(const RwsClient&) = delete;

  /// GET /rw/panel/opmode; value = "AUTO", "MANR", "MANF", ...
  RwsResult get_opmode();
  /// POST /rw/panel/ctrlstate?action=setctrlstate, ctrl-state=motoron|motoroff.
  RwsResult set_motors(bool on);
  /// POST /rw/rapid/execution?action=start (all tasks, continuous).
  RwsResult start_rapid();
  /// POST /rw/rapid/execution?action=stop.
  RwsResult stop_rapid();
  /// POST /rw/rapid/execution?action=resetpp (program pointer to main).
  RwsResult reset_program_pointer();
  /// POST /rw/iosystem/signals/<name>?action=set, lvalue=<value>. `name` may contain the
  /// network/device prefix ("Local/DRV_1/EGM_STOP") where the controller needs one.
  RwsResult set_signal(const std::string& name, int value);
  /// GET /rw/iosystem/signals/<name>; value = the signal's lvalue.
  RwsResult read_signal(const std::string& name);
  /// Writes 0, reads back 0, writes 1, reads back 1; each step retried up to pulse_retries
  /// times. The message names the step that failed.
  RwsResult pulse_signal(const std::string& name);
  /// GET /rw/rapid/symbol/data/RAPID/<task>/<module>/<symbol>; value = the RAPID literal.
  RwsResult read_symbol(const std::string& task, const std::string& module,
                        const std::string& symbol);
  /// POST /rw/rapid/symbol/data/RAPID/<task>/<module>/<symbol>?action=set, value=<literal>.
  RwsResult write_symbol(const std::string& task, const std::string& module,
                         const std::string& symbol, const std::string& literal);

  /// GET any path (for diagnostics).
  RwsResult get(const std::string& path);
  /// POST a form body (already url-encoded key=value&...) to any path.
  RwsResult post(const std::string& path, const std::string& form);

  const RwsConfig& config() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Text of the first element with class="<css_class>" in an RWS XHTML reply ("" if none), e.g.
/// extract_rws_value(body, "opmode") for `<span class="opmode">AUTO</span>`.
std::string extract_rws_value(const std::string& body, const std::string& css_class);

}  // namespace wrench_balancing::yumi
