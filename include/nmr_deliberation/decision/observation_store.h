// What the skill layer said last: the latest state of every resource and
// value of every datum with the time it was read, what was ever seen, and
// the statuses of the skills the node triggered. Literals() turns it into
// the generic W_obs literals of doc/skill_layer_contract.md ("From observations
// to W_obs"); the rule files map them to the theory's vocabulary.
#ifndef NMR_DELIBERATION_DECISION_OBSERVATION_STORE_H_
#define NMR_DELIBERATION_DECISION_OBSERVATION_STORE_H_

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace nmr_deliberation::decision {

// Times are seconds on the node's clock (ROS time, simulated or not).
using Seconds = double;

enum class SkillState { kRunning, kSuccess, kFailure, kInterrupted };

// "running", "success", "failure", "interrupted": the names W_obs uses.
const char* SkillStateName(SkillState state);

struct SkillCall {
  std::string skill;              // e.g. "move_to"
  std::vector<std::string> args;  // e.g. {"home", "t1_start"}

  // The Prolog term W_obs writes for it: "move_to(home,t1_start)", "dive".
  std::string ToTerm() const;
  bool operator==(const SkillCall& other) const {
    return skill == other.skill && args == other.args;
  }
};

// The latest skill execution the store knows of: the one with the highest
// trigger id, triggered by the node or reported by the skill layer.
struct SkillExecution {
  std::uint64_t id = 0;
  SkillCall call;
  // Unset while a trigger the node sent has no status yet.
  std::optional<SkillState> state;
  std::string reason;          // the skill layer's reason for a failure
  Seconds triggered_at = 0.0;  // when the node sent it (0 if it did not)
};

class ObservationStore {
 public:
  void UpdateResource(const std::string& name, const std::string& state,
                      Seconds stamp);
  // A datum that has a value that is not finite is kept as absent.
  void UpdateDatum(const std::string& name, const std::vector<double>& values,
                   Seconds stamp);
  // A status the skill layer reported for trigger `id`.
  void UpdateSkillStatus(std::uint64_t id, const SkillCall& call,
                         SkillState state, const std::string& reason);
  // A trigger the node sent (before any status for it arrived).
  void RecordTrigger(std::uint64_t id, const SkillCall& call, Seconds stamp);

  // The W_obs literals at time `now`, in a fixed order: resource(R,S) and
  // data(D,V...) for what is at most `max_age` old (sorted by name), was(R,S)
  // for every state ever seen (sorted), skill(A,Status) for the latest
  // execution (a trigger the node sent at most `max_age` ago without a
  // status yet counts as running; an older one writes nothing), then
  // succeeded(A) and failed(A) (sorted).
  // A datum of one number is data(D,V), of three data(D,X,Y,Z); the
  // contract has no other length, and such a datum writes no literal.
  std::vector<std::string> Literals(Seconds now, Seconds max_age) const;

  // True when at least one resource or datum is at most `max_age` old.
  bool HasFresh(Seconds now, Seconds max_age) const;
  // True once any resource or datum has been received.
  bool HasReceived() const { return !resources_.empty() || !data_.empty(); }

  std::optional<SkillExecution> LatestSkill() const;
  // Ids the node sends must be larger than every id seen: this one is.
  std::uint64_t NextTriggerId() const { return max_id_ + 1; }

 private:
  struct Reading {
    std::vector<double> values;
    std::string state;
    Seconds stamp = 0.0;
  };
  static bool IsFresh(const Reading& reading, Seconds now, Seconds max_age);

  std::map<std::string, Reading> resources_;
  std::map<std::string, Reading> data_;
  std::set<std::pair<std::string, std::string>> seen_states_;
  std::map<std::uint64_t, SkillExecution> executions_;
  std::set<std::string> succeeded_;
  std::set<std::string> failed_;
  std::uint64_t max_id_ = 0;
};

}  // namespace nmr_deliberation::decision

#endif  // NMR_DELIBERATION_DECISION_OBSERVATION_STORE_H_
