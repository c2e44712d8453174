// What the skill layer said last: the latest state of every resource and
// value of every datum with the time it was read, what was ever seen, and
// the statuses of the skills the node triggered. Literals() turns it into
// the generic W_obs literals of doc/skill_layer_contract.md ("From observations
// to W_obs"); the rule files map them to the theory's vocabulary.
#ifndef NMR_DELIBERATION_DECISION_OBSERVATION_STORE_H_
#define NMR_DELIBERATION_DECISION_OBSERVATION_STORE_H_

#include <cstddef>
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
  Seconds triggered_at = 0.0;  // when the node sent it
  // Set when the trigger got no status in time and was sent once more.
  std::optional<Seconds> resent_at;
  // Set when it got no status after being sent again either: it no longer
  // counts as running.
  bool given_up = false;
};

// What UpdateSkillStatus() did with a status.
enum class StatusUse {
  kStored,
  kNotSent,     // no trigger of this node has its id: ignored
  kOtherSkill,  // the id is this node's trigger of another skill: ignored
  kForgotten,   // older than the triggers kept (the latest 8): ignored
};

// What UpdateResource() did with a reading.
enum class ResourceUse {
  kStored,
  kUnknownName,   // not a resource of the contract: not stored
  kUnknownState,  // not one of its states: the resource counts as unknown
};

// The resources of the skill-layer contract and the states of each; a
// resource whose states include kAnyWaypoint also takes every waypoint
// name of the mission. Empty: every name and state is accepted.
struct KnownResources {
  static constexpr const char* kAnyWaypoint = "{waypoint}";
  std::map<std::string, std::set<std::string>> states;
  std::set<std::string> waypoints;
};

class ObservationStore {
 public:
  // Resources and states outside `known` (when it is not empty) are not
  // stored; see UpdateResource().
  void SetKnownResources(KnownResources known) { known_ = std::move(known); }

  // A resource not in the known ones is not stored (kUnknownName); a known
  // one in a state the contract does not list for it is removed, so that
  // W_obs has neither its former state nor the new one (kUnknownState).
  ResourceUse UpdateResource(const std::string& name, const std::string& state,
                             Seconds stamp);
  // A datum that has a value that is not finite is kept as absent.
  void UpdateDatum(const std::string& name, const std::vector<double>& values,
                   Seconds stamp);
  // A status the skill layer reported for trigger `id`. Only a status of a
  // trigger this store recorded, for the same skill, is stored; any id
  // seen still raises NextTriggerId().
  StatusUse UpdateSkillStatus(std::uint64_t id, const SkillCall& call,
                              SkillState state, const std::string& reason);
  // A trigger the node sent (before any status for it arrived).
  void RecordTrigger(std::uint64_t id, const SkillCall& call, Seconds stamp);
  // Trigger `id` was sent once more at `stamp`, having no status yet.
  void RecordResent(std::uint64_t id, Seconds stamp);
  // Trigger `id` actually went out at `stamp`, later than the cycle's start
  // it was recorded at when the cycle waited (for the planner): its send
  // time, or that of sending it again, is `stamp`, from which the status
  // timeout counts.
  void RecordSentAt(std::uint64_t id, Seconds stamp);
  // Trigger `id` got no status after it was sent again: it no longer
  // counts as running.
  void GiveUp(std::uint64_t id);
  // Forgets every observation and execution, for a new mission; ids go on
  // from the largest one seen.
  void Reset();

  // The node's clock went backwards (a restarted simulator or bag): the
  // readings and trigger times belong to the old timeline, and a reading
  // stamped "in the future" would count as fresh for as long as the jump.
  // Drops every resource and datum (HasReceived() is false until the skill
  // layer speaks again) and the send time of every trigger (none is
  // pending any more: one without a status counts as given up, without a
  // fallback), and forgets that a skill was running (a restarted skill
  // layer runs none: the skill decided next is a new trigger). was/2,
  // succeeded/1, failed/1 and the ids stay.
  void ClockWentBack();

  // The W_obs literals at time `now`, in a fixed order: resource(R,S) and
  // data(D,V...) for what is at most `max_age` old (sorted by name), was(R,S)
  // for every state ever seen (sorted), skill(A,Status) for the latest
  // execution (a trigger without a status yet counts as running until it
  // is given up, then writes nothing), then succeeded(A) and failed(A)
  // (sorted).
  // A datum of one number is data(D,V), of three data(D,X,Y,Z); the
  // contract has no other length, and such a datum writes no literal.
  std::vector<std::string> Literals(Seconds now, Seconds max_age) const;

  // True when at least one resource or datum is at most `max_age` old.
  bool HasFresh(Seconds now, Seconds max_age) const;
  // True once resources and data have both been received (the skill layer
  // publishes both every period; deciding on one alone, e.g. data without
  // any resource, sees a vehicle without localisation and sends it home).
  bool HasReceived() const { return received_resources_ && received_data_; }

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
  void KeepLatestExecutions();

  // Executions kept, the latest ones (by id).
  static constexpr std::size_t kKeptExecutions = 8;

  std::map<std::string, Reading> resources_;
  std::map<std::string, Reading> data_;
  std::set<std::pair<std::string, std::string>> seen_states_;
  std::map<std::uint64_t, SkillExecution> executions_;
  std::set<std::string> succeeded_;
  std::set<std::string> failed_;
  std::uint64_t max_id_ = 0;
  // The largest id dropped by KeepLatestExecutions().
  std::uint64_t forgotten_max_id_ = 0;
  KnownResources known_;
  bool received_resources_ = false;
  bool received_data_ = false;
};

}  // namespace nmr_deliberation::decision

#endif  // NMR_DELIBERATION_DECISION_OBSERVATION_STORE_H_
