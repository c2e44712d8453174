// The rostest checker of the mission scenarios (test/rostest/*.test).
//
// It listens to the decision node's Decision records, to the skill
// layer's triggers and statuses and to /clock while the simulated AUV runs
// a scenario, and asserts, from the <param>s of its <test> element:
//   ~expected_skills    the ordered subsequence of executed skills and the
//                       final status of each, e.g.
//                       "move_to(home,t1_start):success, dive:success,
//                        do_transect(t2_start,t2_end):interrupted"
//                       (an item without arguments matches the skill name
//                       with any arguments; statuses: running, success,
//                       failure, interrupted)
//   ~only_expected      true: the executions are exactly ~expected_skills,
//                       no other skill triggered or interrupted (a trigger
//                       counts even if none of its statuses arrives;
//                       default false)
//   ~forbidden_skills   skills that must never be triggered, names or terms,
//                       comma separated (optional)
//   ~expected_outcome   the outcome of the decision that ends the scenario:
//                       mission_complete, safety, override, fallback, plan
//                       (optional)
//   ~expected_action    the action of that decision, a name or a term
//                       (optional)
//   ~expected_reason    a text its reason must contain (optional)
//   ~expected_cause     its fallback_cause, e.g. planner_timeout (optional)
//   ~react_to           an observation literal; the first decision whose
//                       W_obs holds it must be the ending decision, i.e. the
//                       node reacts in that very cycle (optional)
//   ~end_after          a skill (name or term): decisions before its first
//                       status do not count as the ending one, e.g. a
//                       fallback while the nodes start (optional)
//   ~sim_time_limit     seconds of simulated time from the first clock tick
//                       within which all of the above must be seen
//   ~decision_topic     default decision_node/decision
//   ~status_topic       default skill_layer/status
//   ~trigger_topic      default skill_layer/trigger
// The scenario passes as soon as an ending decision has been seen and the
// expected skills have reached their statuses; it fails when a forbidden
// skill is triggered, when the reaction to ~react_to is not immediate, or
// when the simulated time limit passes first.
//
// Whatever the scenario, it also fails when /clock goes backwards, when a
// trigger was not decided by this vehicle's decision node (no Decision
// record with its id and skill), when a status answers a trigger that this
// decision node did not decide, or when the trigger topic has another
// publisher than the decision node of the vehicle's namespace.
//
// On several machines (test/rostest/vehicle_and_shore.test), ~node_hosts
// lists "NODE:HOST" items, comma separated: the XML-RPC URI of each NODE
// on the master must name HOST (the ROS_HOSTNAME it was started with).
//
// A fleet (test/rostest/fleet.test): ~vehicles lists namespaces, e.g.
// "auv1 auv2"; each vehicle's parameters above are ~<vehicle>/..., its
// topics are resolved in its namespace, and every vehicle must pass, all
// checked at once on one clock.
#include <gtest/gtest.h>
#include <nmr_deliberation/Decision.h>
#include <nmr_deliberation/SkillStatus.h>
#include <nmr_deliberation/SkillTrigger.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>

#include <algorithm>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct ExpectedSkill {
  std::string term;    // "dive", "move_to(home,t1_start)" or "move_to"
  std::string status;  // "success", "failure", "interrupted", "running"
};

struct Execution {
  uint64_t id = 0;
  std::string term;
  std::string status;
};

std::string Trim(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return "";
  const auto end = text.find_last_not_of(" \t\r\n");
  return text.substr(begin, end - begin + 1);
}

std::string WithoutSpaces(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c != ' ' && c != '\t' && c != '\n' && c != '\r') out += c;
  }
  return out;
}

// Splits at the commas that are outside parentheses.
std::vector<std::string> SplitTopLevel(const std::string& text) {
  std::vector<std::string> items;
  std::string current;
  int depth = 0;
  for (char c : text) {
    if (c == '(') ++depth;
    if (c == ')') --depth;
    if (c == ',' && depth == 0) {
      if (!Trim(current).empty()) items.push_back(Trim(current));
      current.clear();
    } else {
      current += c;
    }
  }
  if (!Trim(current).empty()) items.push_back(Trim(current));
  return items;
}

bool IsStatusName(const std::string& status) {
  return status == "running" || status == "success" || status == "failure" ||
         status == "interrupted";
}

// "move_to(home,t1_start):success" -> {move_to(home,t1_start), success}.
std::vector<ExpectedSkill> ParseExpectedSkills(const std::string& text) {
  std::vector<ExpectedSkill> skills;
  for (const std::string& item : SplitTopLevel(text)) {
    const auto colon = item.rfind(':');
    if (colon == std::string::npos) {
      ADD_FAILURE() << "~expected_skills: '" << item
                    << "' has no ':status' suffix";
      continue;
    }
    ExpectedSkill skill{WithoutSpaces(item.substr(0, colon)),
                        Trim(item.substr(colon + 1))};
    if (!IsStatusName(skill.status)) {
      ADD_FAILURE() << "~expected_skills: unknown status '" << skill.status
                    << "' in '" << item << "'";
      continue;
    }
    skills.push_back(skill);
  }
  return skills;
}

std::string SkillTerm(const std::string& name,
                      const std::vector<std::string>& args) {
  if (args.empty()) return name;
  std::string term = name + "(";
  for (size_t i = 0; i < args.size(); ++i) {
    if (i > 0) term += ",";
    term += args[i];
  }
  return term + ")";
}

std::string SkillName(const std::string& term) {
  return term.substr(0, term.find('('));
}

// A pattern without arguments names the skill whatever its arguments.
bool TermMatches(const std::string& pattern, const std::string& term) {
  if (pattern.find('(') == std::string::npos) {
    return SkillName(term) == pattern;
  }
  return pattern == term;
}

std::string StatusName(uint8_t status) {
  switch (status) {
    case nmr_deliberation::SkillStatus::RUNNING:
      return "running";
    case nmr_deliberation::SkillStatus::SUCCESS:
      return "success";
    case nmr_deliberation::SkillStatus::FAILURE:
      return "failure";
    case nmr_deliberation::SkillStatus::INTERRUPTED:
      return "interrupted";
  }
  return "unknown(" + std::to_string(status) + ")";
}

// Length of the longest prefix of `expected` that is a subsequence of
// `executions` (in trigger order); greedy matching finds it.
size_t MatchedPrefix(const std::vector<ExpectedSkill>& expected,
                     const std::vector<Execution>& executions) {
  size_t matched = 0;
  for (const Execution& execution : executions) {
    if (matched == expected.size()) break;
    if (TermMatches(expected[matched].term, execution.term) &&
        expected[matched].status == execution.status) {
      ++matched;
    }
  }
  return matched;
}

// The publishers of `topic` on the master; false when it cannot be asked.
bool TopicPublishers(const std::string& topic, std::set<std::string>* nodes) {
  XmlRpc::XmlRpcValue request(std::string("/mission_checker"));
  XmlRpc::XmlRpcValue response;
  XmlRpc::XmlRpcValue payload;
  if (!ros::master::execute("getSystemState", request, response, payload,
                            false)) {
    return false;
  }
  XmlRpc::XmlRpcValue& publishers = payload[0];
  for (int i = 0; i < publishers.size(); ++i) {
    if (static_cast<std::string>(publishers[i][0]) != topic) continue;
    for (int j = 0; j < publishers[i][1].size(); ++j) {
      nodes->insert(static_cast<std::string>(publishers[i][1][j]));
    }
  }
  return true;
}

// The host of the XML-RPC URI the master has for `node`; "" if none.
std::string NodeHost(const std::string& node) {
  XmlRpc::XmlRpcValue request;
  request[0] = std::string("/mission_checker");
  request[1] = node;
  XmlRpc::XmlRpcValue response;
  XmlRpc::XmlRpcValue payload;
  if (!ros::master::execute("lookupNode", request, response, payload, false)) {
    return "";
  }
  const std::string uri = payload;  // http://HOST:PORT/
  const auto begin = uri.find("://");
  if (begin == std::string::npos) return "";
  const auto end = uri.find(':', begin + 3);
  return uri.substr(begin + 3, end - begin - 3);
}

// The violations of ~node_hosts ("NODE:HOST, ...").
std::vector<std::string> NodeHostViolations(const std::string& node_hosts) {
  std::vector<std::string> violations;
  for (const std::string& item : SplitTopLevel(node_hosts)) {
    const auto colon = item.rfind(':');
    if (colon == std::string::npos) {
      violations.push_back("~node_hosts: '" + item + "' is not NODE:HOST");
      continue;
    }
    const std::string node = Trim(item.substr(0, colon));
    const std::string host = Trim(item.substr(colon + 1));
    const std::string actual = NodeHost(node);
    if (actual != host) {
      violations.push_back(node + " runs on '" + actual + "', expected '" +
                           host + "'");
    }
  }
  return violations;
}

class MissionChecker {
 public:
  // `vehicle`: "" for the checker's own namespace, else a namespace relative
  // to it whose parameters are ~<vehicle>/...
  explicit MissionChecker(const std::string& vehicle)
      : node_(vehicle.empty() ? ros::NodeHandle() : ros::NodeHandle(vehicle)),
        private_(vehicle.empty() ? ros::NodeHandle("~")
                                 : ros::NodeHandle("~" + vehicle)),
        vehicle_(vehicle) {
    private_.param<std::string>("decision_topic", decision_topic_,
                                "decision_node/decision");
    private_.param<std::string>("status_topic", status_topic_,
                                "skill_layer/status");
    private_.param<std::string>("trigger_topic", trigger_topic_,
                                "skill_layer/trigger");
    std::string expected_skills;
    std::string forbidden_skills;
    private_.param<std::string>("expected_skills", expected_skills, "");
    private_.param<std::string>("forbidden_skills", forbidden_skills, "");
    private_.param<std::string>("expected_outcome", expected_outcome_, "");
    private_.param<std::string>("expected_action", expected_action_, "");
    private_.param<std::string>("expected_reason", expected_reason_, "");
    private_.param<std::string>("expected_cause", expected_cause_, "");
    private_.param<std::string>("react_to", react_to_, "");
    private_.param<std::string>("end_after", end_after_, "");
    private_.param<double>("sim_time_limit", sim_time_limit_, 0.0);
    private_.param<bool>("only_expected", only_expected_, false);
    expected_action_ = WithoutSpaces(expected_action_);
    react_to_ = WithoutSpaces(react_to_);
    end_after_ = WithoutSpaces(end_after_);
    end_after_seen_ = end_after_.empty();
    expected_ = ParseExpectedSkills(expected_skills);
    for (const std::string& item : SplitTopLevel(forbidden_skills)) {
      forbidden_.push_back(WithoutSpaces(item));
    }
    decisions_ = node_.subscribe(decision_topic_, 1000,
                                 &MissionChecker::OnDecision, this);
    statuses_ =
        node_.subscribe(status_topic_, 1000, &MissionChecker::OnStatus, this);
    triggers_ =
        node_.subscribe(trigger_topic_, 1000, &MissionChecker::OnTrigger, this);
    clock_ = node_.subscribe("/clock", 1000, &MissionChecker::OnClock, this);
  }

  const std::string& name() const { return vehicle_; }

  bool Configured() const {
    return sim_time_limit_ > 0.0 &&
           (!expected_.empty() || !expected_outcome_.empty() ||
            !expected_action_.empty());
  }

  // Whether the scenario's end has been seen (true once it has), with no
  // execution besides the expected ones under ~only_expected.
  bool Ended() const {
    return ended_ &&
           MatchedPrefix(expected_, executions_) == expected_.size() &&
           !(only_expected_ && executions_.size() != expected_.size());
  }

  // Whether a check has failed or the simulated time limit has passed,
  // `now` being the current simulated time.
  bool Failed(const ros::Time& now) {
    if (!violations_.empty()) return true;
    if (only_expected_ && ended_ &&
        MatchedPrefix(expected_, executions_) == expected_.size() &&
        executions_.size() != expected_.size()) {
      violations_.push_back(
          std::to_string(executions_.size() - expected_.size()) +
          " execution(s) besides the expected ones");
      return true;
    }
    if (start_.isZero() && !now.isZero()) start_ = now;
    if (!start_.isZero() && (now - start_).toSec() > sim_time_limit_) {
      elapsed_ = (now - start_).toSec();
      return true;
    }
    return false;
  }

  // The checks that need the whole run: every trigger decided by this
  // vehicle's decision node, every status answering one of its triggers,
  // the trigger topic published by that node alone.
  void CheckOwnership() {
    uint64_t last_decided = 0;
    for (const auto& [id, term] : decided_)
      last_decided = std::max(last_decided, id);
    for (const auto& [id, term] : triggered_) {
      if (id > last_decided) continue;  // its Decision record may follow
      const auto decided = decided_.find(id);
      if (decided == decided_.end() || decided->second != term) {
        violations_.push_back("trigger " + std::to_string(id) + " " + term +
                              " on " + triggers_.getTopic() +
                              " is not in this vehicle's Decision records");
      }
    }
    for (const Execution& execution : executions_) {
      if (execution.id > last_decided) continue;
      const auto decided = decided_.find(execution.id);
      if (decided == decided_.end() || decided->second != execution.term) {
        violations_.push_back("status of " + std::to_string(execution.id) +
                              " " + execution.term + " on " +
                              statuses_.getTopic() +
                              " answers no trigger of this vehicle");
      }
    }
    std::set<std::string> publishers;
    if (!TopicPublishers(triggers_.getTopic(), &publishers)) {
      violations_.push_back("the master does not answer getSystemState");
      return;
    }
    const std::string own = node_.resolveName("decision_node");
    for (const std::string& publisher : publishers) {
      if (publisher != own) {
        violations_.push_back(publisher + " publishes " + triggers_.getTopic() +
                              " (only " + own + " may)");
      }
    }
  }

  bool Passed() const { return violations_.empty() && Ended(); }

  std::string Report() const {
    std::ostringstream out;
    if (!vehicle_.empty()) out << "vehicle " << vehicle_ << ":\n";
    out << "expected skills (in order):";
    for (const ExpectedSkill& skill : expected_) {
      out << " " << skill.term << ":" << skill.status;
    }
    out << "\nmatched the first " << MatchedPrefix(expected_, executions_)
        << " of " << expected_.size() << "\nexecuted skills:";
    for (const Execution& execution : executions_) {
      out << " [" << execution.id << "] " << execution.term << ":"
          << execution.status;
    }
    out << "\nending decision (outcome '" << expected_outcome_ << "', action '"
        << expected_action_ << "', reason containing '" << expected_reason_
        << "', fallback cause '" << expected_cause_
        << "'): " << (ended_ ? "seen" : "not seen");
    if (elapsed_ > 0.0) {
      out << "\nsimulated time limit of " << sim_time_limit_ << " s passed ("
          << elapsed_ << " s)";
    }
    out << "\ndecisions received: " << decision_count_
        << ", triggers: " << triggered_.size() << "\nlast decisions:";
    for (const std::string& line : last_decisions_) out << "\n  " << line;
    for (const std::string& violation : violations_) {
      out << "\nVIOLATION: " << violation;
    }
    return out.str();
  }

 private:
  bool IsEnd(const nmr_deliberation::Decision& decision) const {
    if (expected_outcome_.empty() && expected_action_.empty() &&
        expected_reason_.empty() && expected_cause_.empty()) {
      return true;  // only the skill sequence is asserted
    }
    if (!expected_outcome_.empty() && decision.outcome != expected_outcome_) {
      return false;
    }
    if (!expected_action_.empty() &&
        !TermMatches(expected_action_,
                     SkillTerm(decision.action, decision.action_args))) {
      return false;
    }
    if (!expected_cause_.empty() &&
        decision.fallback_cause != expected_cause_) {
      return false;
    }
    return expected_reason_.empty() ||
           decision.reason.find(expected_reason_) != std::string::npos;
  }

  void CheckForbidden(const std::string& term, const std::string& where) {
    for (const std::string& pattern : forbidden_) {
      if (TermMatches(pattern, term)) {
        violations_.push_back("forbidden skill " + term + " triggered (" +
                              where + ")");
      }
    }
  }

  void OnDecision(const nmr_deliberation::Decision& decision) {
    ++decision_count_;
    const std::string action = SkillTerm(decision.action, decision.action_args);
    std::ostringstream line;
    line << "cycle " << decision.cycle << " t=" << decision.header.stamp.toSec()
         << " " << decision.outcome << " " << action << " (" << decision.reason
         << ")";
    if (!decision.fallback_cause.empty()) {
      line << " cause " << decision.fallback_cause;
    }
    last_decisions_.push_back(line.str());
    if (last_decisions_.size() > 8) {
      last_decisions_.erase(last_decisions_.begin());
    }
    if (decision.trigger_id != 0) {
      decided_[decision.trigger_id] = action;
    }
    if (decision.trigger_id != 0 && !decision.action.empty()) {
      CheckForbidden(action,
                     "decision cycle " + std::to_string(decision.cycle));
      // A trigger whose statuses are all lost is an execution too.
      Record(decision.trigger_id, action, "triggered", false);
    }
    if (!react_to_.empty() && !reacted_) {
      const bool observed = std::any_of(decision.observations.begin(),
                                        decision.observations.end(),
                                        [this](const std::string& o) {
                                          return WithoutSpaces(o) == react_to_;
                                        });
      if (observed) {
        reacted_ = true;
        if (!IsEnd(decision)) {
          violations_.push_back("cycle " + std::to_string(decision.cycle) +
                                " observed " + react_to_ + " but decided " +
                                line.str());
        }
      }
    }
    if (IsEnd(decision) && (react_to_.empty() || reacted_) && end_after_seen_) {
      ended_ = true;
    }
  }

  void OnTrigger(const nmr_deliberation::SkillTrigger& trigger) {
    const std::string term = SkillTerm(trigger.skill, trigger.args);
    // A trigger without a status is sent once more with its id (the
    // skill-layer contract's status timeout); an id sent for another
    // skill, or a third time, is not this node's doing.
    const auto [known, added] = triggered_.emplace(trigger.id, term);
    const int sent = ++sent_count_[trigger.id];
    if (!added && known->second != term) {
      violations_.push_back("trigger id " + std::to_string(trigger.id) +
                            " sent for " + known->second + " and for " + term +
                            " on " + triggers_.getTopic());
    } else if (sent > 2) {
      violations_.push_back("trigger id " + std::to_string(trigger.id) +
                            " sent " + std::to_string(sent) + " times on " +
                            triggers_.getTopic());
    }
  }

  void OnClock(const rosgraph_msgs::Clock& clock) {
    if (clock.clock < last_clock_) {
      violations_.push_back("/clock went back from " +
                            std::to_string(last_clock_.toSec()) + " to " +
                            std::to_string(clock.clock.toSec()) + " s");
    }
    last_clock_ = clock.clock;
  }

  void OnStatus(const nmr_deliberation::SkillStatus& status) {
    const std::string term = SkillTerm(status.skill, status.args);
    if (!end_after_seen_ && TermMatches(end_after_, term)) {
      end_after_seen_ = true;
    }
    if (Record(status.id, term, StatusName(status.status), true)) {
      CheckForbidden(term, "skill status id " + std::to_string(status.id));
    }
  }

  // Adds execution `id`, or sets its status when `update`. True when it is
  // new.
  bool Record(uint64_t id, const std::string& term, const std::string& status,
              bool update) {
    auto found = std::find_if(executions_.begin(), executions_.end(),
                              [id](const Execution& e) { return e.id == id; });
    if (found != executions_.end()) {
      if (update) found->status = status;
      return false;
    }
    // Keep trigger order even if statuses of two ids arrive interleaved.
    auto position =
        std::find_if(executions_.begin(), executions_.end(),
                     [id](const Execution& e) { return e.id > id; });
    executions_.insert(position, Execution{id, term, status});
    return true;
  }

  ros::NodeHandle node_;
  ros::NodeHandle private_;
  std::string vehicle_;
  std::string decision_topic_;
  std::string status_topic_;
  std::string trigger_topic_;
  std::string expected_outcome_;
  std::string expected_action_;
  std::string expected_reason_;
  std::string expected_cause_;
  std::string react_to_;
  std::string end_after_;
  bool end_after_seen_ = true;
  bool only_expected_ = false;
  double sim_time_limit_ = 0.0;
  double elapsed_ = 0.0;
  std::vector<ExpectedSkill> expected_;
  std::vector<std::string> forbidden_;
  std::vector<Execution> executions_;
  std::vector<std::string> last_decisions_;
  std::vector<std::string> violations_;
  std::map<uint64_t, std::string> decided_;    // trigger id -> skill term
  std::map<uint64_t, std::string> triggered_;  // trigger id -> skill term
  std::map<uint64_t, int> sent_count_;         // trigger id -> times sent
  ros::Time start_;
  ros::Time last_clock_;
  uint64_t decision_count_ = 0;
  bool ended_ = false;
  bool reacted_ = false;
  ros::Subscriber decisions_;
  ros::Subscriber statuses_;
  ros::Subscriber triggers_;
  ros::Subscriber clock_;
};

// Spins until every checker has seen its scenario's end or one has failed.
// Returns true when all ended in time and passed the ownership checks.
bool RunAll(std::vector<std::unique_ptr<MissionChecker>>& checkers) {
  while (ros::ok()) {
    ros::spinOnce();
    const ros::Time now = ros::Time::now();
    bool all_ended = true;
    for (auto& checker : checkers) {
      if (checker->Failed(now)) return false;
      all_ended = all_ended && checker->Ended();
    }
    if (all_ended) {
      ros::spinOnce();  // what arrived with the last decision
      bool passed = true;
      for (auto& checker : checkers) {
        checker->CheckOwnership();
        passed = passed && checker->Passed();
      }
      return passed;
    }
    ros::WallDuration(0.005).sleep();
  }
  return false;
}

TEST(MissionScenario, SkillsAndEndAsExpected) {
  std::string vehicles;
  ros::NodeHandle("~").param<std::string>("vehicles", vehicles, "");
  std::vector<std::unique_ptr<MissionChecker>> checkers;
  std::istringstream names(vehicles);
  for (std::string name; names >> name;) {
    checkers.push_back(std::make_unique<MissionChecker>(name));
  }
  if (checkers.empty())
    checkers.push_back(std::make_unique<MissionChecker>(""));
  for (const auto& checker : checkers) {
    ASSERT_TRUE(checker->Configured())
        << checker->name()
        << ": the <test> needs ~sim_time_limit and at least one of "
           "~expected_skills, ~expected_outcome, ~expected_action";
  }
  const bool passed = RunAll(checkers);
  std::string report;
  for (const auto& checker : checkers) report += checker->Report() + "\n";
  EXPECT_TRUE(passed) << report;
  std::string node_hosts;
  ros::NodeHandle("~").param<std::string>("node_hosts", node_hosts, "");
  for (const std::string& violation : NodeHostViolations(node_hosts)) {
    ADD_FAILURE() << violation;
  }
  std::cout << report << std::endl;
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "mission_checker");
  return RUN_ALL_TESTS();
}
