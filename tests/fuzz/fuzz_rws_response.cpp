// Fuzzes yumi::extract_rws_value(), which reads every value the RWS client takes from the
// controller's XHTML replies (opmode, signal lvalues, RAPID symbols, error messages). The input is
// the reply body; the element class asked for is one the client uses, chosen by the first byte,
// or, when that byte is past the list, the text up to the first newline. Checks (docs/fuzzing.md):
// - never crashes or throws anything but std::bad_alloc, whatever the body;
// - the value is a piece of the body and contains no '<' (it is one element's text);
// - a non-empty value comes from a body that has class="<class>" or class='<class>'.

#include <cstddef>
#include <cstdint>
#include <string>

#include <wrench_balancing/yumi/rws_client.hpp>

#include "fuzz_check.hpp"

namespace {

// The classes the RWS client reads (src/yumi/rws_client.cpp).
const char* const kClasses[] = {"opmode", "lvalue", "value", "msg"};
constexpr std::size_t kClassCount = sizeof(kClasses) / sizeof(kClasses[0]);

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::string css_class;
  std::string body;
  if (data[0] < kClassCount) {
    css_class = kClasses[data[0]];
    body = input.substr(1);
  } else {
    const std::size_t newline = input.find('\n');
    css_class = input.substr(0, newline);
    body = newline == std::string::npos ? std::string() : input.substr(newline + 1);
  }
  const std::string value = wrench_balancing::yumi::extract_rws_value(body, css_class);
  if (value.empty()) return 0;
  WB_FUZZ_CHECK(body.find(value) != std::string::npos, "the value is not a piece of the body");
  WB_FUZZ_CHECK(value.find('<') == std::string::npos, "the value runs into the next tag");
  WB_FUZZ_CHECK(body.find("class=\"" + css_class + "\"") != std::string::npos ||
                    body.find("class='" + css_class + "'") != std::string::npos,
                "a value from a body without the class");
  return 0;
}
