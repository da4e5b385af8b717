#include "ipc/topics.hpp"

#include <memory>
#include <string>

#include "ipc/dds_error.hpp"

namespace needlesteer::ipc {

dds_qos_t* make_qos(const TopicQos& qos) {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, qos.reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT,
                       DDS_MSECS(100));
  dds_qset_durability(
      q, qos.transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, qos.depth);
  return q;
}

dds_entity_t create_topic(dds_entity_t participant, const dds_topic_descriptor_t* descriptor,
                          const char* name, const TopicQos& qos) {
  const std::unique_ptr<dds_qos_t, decltype(&dds_delete_qos)> q(make_qos(qos), &dds_delete_qos);
  return checked(dds_create_topic(participant, descriptor, name, q.get(), nullptr),
                 std::string("DDS topic ") + name);
}

}  // namespace needlesteer::ipc
