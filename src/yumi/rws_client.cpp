#include <wrench_balancing/yumi/rws_client.hpp>

#include <curl/curl.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <mutex>

#include <wrench_balancing/core/assert.hpp>

namespace wrench_balancing::yumi {

namespace {

std::size_t append_body(char* data, std::size_t size, std::size_t count, void* user) {
  static_cast<std::string*>(user)->append(data, size * count);
  return size * count;
}

void global_init() {
  static std::once_flag once;
  std::call_once(once, [] { curl_global_init(CURL_GLOBAL_DEFAULT); });
}

long to_ms(double seconds) { return static_cast<long>(std::lround(seconds * 1e3)); }

}  // namespace

std::string extract_rws_value(const std::string& body, const std::string& css_class) {
  for (const char quote : {'"', '\''}) {
    const std::string key = std::string("class=") + quote + css_class + quote;
    const std::size_t at = body.find(key);
    if (at == std::string::npos) continue;
    const std::size_t open_end = body.find('>', at + key.size());
    if (open_end == std::string::npos) return "";
    const std::size_t close = body.find('<', open_end + 1);
    if (close == std::string::npos) return "";
    return body.substr(open_end + 1, close - open_end - 1);
  }
  return "";
}

struct RwsClient::Impl {
  explicit Impl(RwsConfig c) : config(std::move(c)) {}
  ~Impl() {
    if (curl != nullptr) curl_easy_cleanup(curl);
  }

  RwsConfig config;
  CURL* curl = nullptr;
  char error[CURL_ERROR_SIZE] = {};

  std::string endpoint() const { return config.host + ":" + std::to_string(config.port); }

  std::string escape(const std::string& s) {
    char* e = curl_easy_escape(curl, s.c_str(), static_cast<int>(s.size()));
    std::string out = e != nullptr ? e : "";
    curl_free(e);
    return out;
  }

  RwsResult request(const char* method, const std::string& path, const std::string* form) {
    RwsResult r;
    const std::string what = std::string("RWS ") + method + " " + path + ": ";
    if (curl == nullptr) {
      r.message = what + "libcurl could not create a handle";
      return r;
    }
    const std::string url = "http://" + endpoint() + path;
    curl_easy_setopt(curl, CURLOPT_URL, url.c_str());
    if (form != nullptr) {
      curl_easy_setopt(curl, CURLOPT_POST, 1L);
      curl_easy_setopt(curl, CURLOPT_POSTFIELDSIZE, static_cast<long>(form->size()));
      curl_easy_setopt(curl, CURLOPT_COPYPOSTFIELDS, form->c_str());
    } else {
      curl_easy_setopt(curl, CURLOPT_HTTPGET, 1L);
    }
    std::string body;
    curl_easy_setopt(curl, CURLOPT_WRITEDATA, &body);
    error[0] = '\0';
    const CURLcode code = curl_easy_perform(curl);
    curl_easy_setopt(curl, CURLOPT_WRITEDATA, nullptr);
    if (code != CURLE_OK) {
      long os_errno = 0;
      curl_easy_getinfo(curl, CURLINFO_OS_ERRNO, &os_errno);
      const std::string detail = error[0] != '\0' ? error : curl_easy_strerror(code);
      if (code == CURLE_COULDNT_CONNECT && os_errno == ECONNREFUSED) {
        r.message = what + "connection refused to " + endpoint();
      } else if (code == CURLE_COULDNT_CONNECT) {
        r.message = what + "cannot connect to " + endpoint() + " (" + detail + ")";
      } else if (code == CURLE_OPERATION_TIMEDOUT) {
        r.message = what + "timed out talking to " + endpoint() + " (" + detail + ")";
      } else if (code == CURLE_COULDNT_RESOLVE_HOST) {
        r.message = what + "cannot resolve host '" + config.host + "'";
      } else {
        r.message = what + detail + " (" + endpoint() + ")";
      }
      return r;
    }
    curl_easy_getinfo(curl, CURLINFO_RESPONSE_CODE, &r.http_status);
    r.body = std::move(body);
    if (r.http_status < 200 || r.http_status >= 300) {
      r.message = what + "HTTP " + std::to_string(r.http_status);
      if (r.http_status == 401) {
        r.message += " (digest authentication failed for user '" + config.user + "')";
      }
      const std::string msg = extract_rws_value(r.body, "msg");
      if (!msg.empty()) r.message += " " + msg;
      return r;
    }
    r.ok = true;
    return r;
  }

  RwsResult read_value(const std::string& path, const std::string& css_class) {
    RwsResult r = request("GET", path, nullptr);
    if (!r.ok) return r;
    r.value = extract_rws_value(r.body, css_class);
    if (r.value.empty()) {
      r.ok = false;
      r.message = "RWS GET " + path + ": reply has no element of class '" + css_class + "'";
    }
    return r;
  }
};

void RwsConfig::validate(const std::string& where) const {
  if (host.empty()) throw_invalid_argument(where, "host", "\"\"", "must not be empty");
  if (port == 0) throw_invalid_argument(where, "port", port, "must be in 1..65535");
  if (!(connect_timeout > 0.0) || !std::isfinite(connect_timeout)) {
    throw_invalid_argument(where, "connect_timeout", connect_timeout,
                           "must be positive and finite [s]");
  }
  if (!(request_timeout > 0.0) || !std::isfinite(request_timeout)) {
    throw_invalid_argument(where, "request_timeout", request_timeout,
                           "must be positive and finite [s]");
  }
  if (pulse_retries < 1 || pulse_retries > 100) {
    throw_invalid_argument(where, "pulse_retries", pulse_retries, "must be in [1, 100]");
  }
}

RwsClient::RwsClient(RwsConfig config) : impl_(std::make_unique<Impl>(std::move(config))) {
  const RwsConfig& c = impl_->config;
  c.validate();
  global_init();
  CURL* curl = curl_easy_init();
  impl_->curl = curl;
  if (curl == nullptr) return;  // every request then reports the failure
  const std::string credentials = c.user + ":" + c.password;
  curl_easy_setopt(curl, CURLOPT_NOSIGNAL, 1L);
  curl_easy_setopt(curl, CURLOPT_ERRORBUFFER, impl_->error);
  curl_easy_setopt(curl, CURLOPT_WRITEFUNCTION, append_body);
  curl_easy_setopt(curl, CURLOPT_HTTPAUTH, static_cast<long>(CURLAUTH_DIGEST));
  curl_easy_setopt(curl, CURLOPT_USERPWD, credentials.c_str());
  curl_easy_setopt(curl, CURLOPT_COOKIEFILE, "");  // in-memory cookie engine: session cookie
  curl_easy_setopt(curl, CURLOPT_CONNECTTIMEOUT_MS, to_ms(c.connect_timeout));
  curl_easy_setopt(curl, CURLOPT_TIMEOUT_MS, to_ms(c.request_timeout));
  curl_easy_setopt(curl, CURLOPT_FOLLOWLOCATION, 0L);
}

RwsClient::~RwsClient() = default;

RwsResult RwsClient::get_opmode() { return impl_->read_value("/rw/panel/opmode", "opmode"); }

RwsResult RwsClient::set_motors(bool on) {
  return post("/rw/panel/ctrlstate?action=setctrlstate",
              std::string("ctrl-state=") + (on ? "motoron" : "motoroff"));
}

RwsResult RwsClient::start_rapid() {
  // RWS 1.0 wants the full set of start parameters (unverified against hardware).
  return post("/rw/rapid/execution?action=start",
              "regain=continue&execmode=continue&cycle=forever&condition=none&stopatbp=disabled"
              "&alltaskbytsp=false");
}

RwsResult RwsClient::stop_rapid() {
  return post("/rw/rapid/execution?action=stop", "stopmode=stop&usetsp=normal");
}

RwsResult RwsClient::reset_program_pointer() {
  return post("/rw/rapid/execution?action=resetpp", "");
}

RwsResult RwsClient::set_signal(const std::string& name, int value) {
  return post("/rw/iosystem/signals/" + name + "?action=set", "lvalue=" + std::to_string(value));
}

RwsResult RwsClient::read_signal(const std::string& name) {
  return impl_->read_value("/rw/iosystem/signals/" + name, "lvalue");
}

RwsResult RwsClient::pulse_signal(const std::string& name) {
  const int attempts = impl_->config.pulse_retries;
  RwsResult last;
  for (const int level : {0, 1}) {
    bool written = false;
    for (int a = 0; a < attempts && !written; ++a) {
      last = set_signal(name, level);
      written = last.ok;
    }
    if (!written) {
      last.message = "pulse " + name + ": writing " + std::to_string(level) + " failed after " +
                     std::to_string(attempts) + " attempts: " + last.message;
      return last;
    }
    bool confirmed = false;
    for (int a = 0; a < attempts && !confirmed; ++a) {
      last = read_signal(name);
      confirmed = last.ok && last.value == std::to_string(level);
    }
    if (!confirmed) {
      last.ok = false;
      last.message = "pulse " + name + ": read-back of " + std::to_string(level) +
                     " failed after " + std::to_string(attempts) + " attempts: " +
                     (last.message.empty() ? "signal reads " + last.value : last.message);
      return last;
    }
  }
  last.value.clear();
  return last;
}

RwsResult RwsClient::read_symbol(const std::string& task, const std::string& module,
                                 const std::string& symbol) {
  return impl_->read_value("/rw/rapid/symbol/data/RAPID/" + task + "/" + module + "/" + symbol,
                           "value");
}

RwsResult RwsClient::write_symbol(const std::string& task, const std::string& module,
                                  const std::string& symbol, const std::string& literal) {
  return post("/rw/rapid/symbol/data/RAPID/" + task + "/" + module + "/" + symbol + "?action=set",
              "value=" + impl_->escape(literal));
}

RwsResult RwsClient::get(const std::string& path) { return impl_->request("GET", path, nullptr); }

RwsResult RwsClient::post(const std::string& path, const std::string& form) {
  return impl_->request("POST", path, &form);
}

const RwsConfig& RwsClient::config() const noexcept { return impl_->config; }

}  // namespace wrench_balancing::yumi
