// The frame every service callback of the decision node shares: a refusal
// sets ok = false and says why in the response's error field, and no
// exception leaves the callback (it becomes such a refusal). The error
// field is `errors` (a list) where the response has one, `message` where it
// has that, `error` otherwise.
#ifndef NMR_DELIBERATION_NODE_SERVICE_ANSWER_H_
#define NMR_DELIBERATION_NODE_SERVICE_ANSWER_H_

#include <exception>
#include <string>
#include <type_traits>
#include <utility>

namespace nmr_deliberation::node {

// The answer of a service called from inside a cycle (the planner's wait
// delivers pending callbacks).
inline constexpr const char* kCycleRunning =
    "a decision cycle is running; call again";

namespace service_answer_detail {

template <typename Response, typename = void>
struct HasErrors : std::false_type {};
template <typename Response>
struct HasErrors<
    Response,
    std::void_t<decltype(std::declval<Response&>().errors.push_back(""))>>
    : std::true_type {};

template <typename Response, typename = void>
struct HasMessage : std::false_type {};
template <typename Response>
struct HasMessage<Response,
                  std::void_t<decltype(std::declval<Response&>().message)>>
    : std::true_type {};

}  // namespace service_answer_detail

// ok = false, and `why` in the response's error field.
template <typename Response>
void Refuse(Response& response, const std::string& why) {
  response.ok = false;
  if constexpr (service_answer_detail::HasErrors<Response>::value) {
    response.errors.push_back(why);
  } else if constexpr (service_answer_detail::HasMessage<Response>::value) {
    response.message = why;
  } else {
    response.error = why;
  }
}

// Runs `fill()`, which fills `response`; an exception it throws is a
// refusal with the exception's text. Returns true, the callback's answer
// to roscpp (the call was served; `ok` says how).
template <typename Response, typename Fill>
bool AnswerService(Response& response, Fill&& fill) {
  try {
    std::forward<Fill>(fill)();
  } catch (const std::exception& e) {
    Refuse(response, e.what());
  }
  return true;
}

}  // namespace nmr_deliberation::node

#endif  // NMR_DELIBERATION_NODE_SERVICE_ANSWER_H_
