// Pure conversions between the package's messages and the decision layer's
// types. No node state, no side effect besides the store updates.
#ifndef NMR_DELIBERATION_NODE_MSG_CONVERSION_H_
#define NMR_DELIBERATION_NODE_MSG_CONVERSION_H_

#include <optional>
#include <string>
#include <vector>

#include <ros/time.h>

#include "nmr_deliberation/BlockedDefault.h"
#include "nmr_deliberation/DataValues.h"
#include "nmr_deliberation/Decision.h"
#include "nmr_deliberation/GetExtension.h"
#include "nmr_deliberation/ResourceStates.h"
#include "nmr_deliberation/SkillStatus.h"
#include "nmr_deliberation/SkillTrigger.h"
#include "nmr_deliberation/WhatIf.h"
#include "nmr_deliberation/decision/decision.h"
#include "nmr_deliberation/decision/deliberator.h"
#include "nmr_deliberation/decision/observation_store.h"

namespace nmr_deliberation::node {

// The time a message's values were read: its header stamp, or `received`
// when the publisher left it zero.
double StampOf(const std_msgs::Header& header, const ros::Time& received);

// A resource the store did not take as it was (ObservationStore::
// UpdateResource()).
struct RefusedResource {
  std::string name;
  std::string state;
  decision::ResourceUse use;
};
// The resources the store refused, in message order.
std::vector<RefusedResource> AddToStore(const ResourceStates& msg,
                                        const ros::Time& received,
                                        decision::ObservationStore& store);
void AddToStore(const DataValues& msg, const ros::Time& received,
                decision::ObservationStore& store);
// What the store did with it (ObservationStore::UpdateSkillStatus());
// nullopt, and nothing stored, for a status value outside SkillStatus's
// constants.
std::optional<decision::StatusUse> AddToStore(
    const SkillStatus& msg, decision::ObservationStore& store);

std::optional<decision::SkillState> ToSkillState(std::uint8_t status);

BlockedDefault ToMsg(const reasoning::BlockedDefault& blocked);
nmr_deliberation::Decision ToMsg(const decision::Decision& decision);
SkillTrigger ToTrigger(const decision::Decision& decision,
                       const ros::Time& stamp);

// ~get_extension's answer on the latest cycle's record (ok = true).
void FillResponse(const decision::Decision& decision,
                  GetExtension::Response& response);
// ~what_if's answer (ok = true).
void FillResponse(const decision::WhatIfAnswer& answer,
                  WhatIf::Response& response);

}  // namespace nmr_deliberation::node

#endif  // NMR_DELIBERATION_NODE_MSG_CONVERSION_H_
