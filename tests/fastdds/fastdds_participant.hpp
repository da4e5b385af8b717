#pragma once
// What the Fast DDS test programs share (fastdds_client, ros2_cell): a participant pinned to
// loopback as the daemon's loopback profile is, writers and readers with a topic's QoS, and
// taking samples. eProsima Fast DDS only: nothing of the project's Cyclone code.
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace fastdds_test {

namespace fdds = eprosima::fastdds::dds;

struct TopicQos {
  bool reliable;
  bool transient_local;
  int depth;
};

template <class Qos>
void apply(Qos& qos, const TopicQos& topic) {
  qos.reliability().kind =
      topic.reliable ? fdds::RELIABLE_RELIABILITY_QOS : fdds::BEST_EFFORT_RELIABILITY_QOS;
  qos.durability().kind =
      topic.transient_local ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS : fdds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = topic.depth;
}

// Loopback only: UDP on 127.0.0.1, no shared memory, unicast discovery to 127.0.0.1 (the
// daemon's loopback profile has no multicast).
inline fdds::DomainParticipantQos loopback_qos() {
  fdds::DomainParticipantQos qos = fdds::PARTICIPANT_QOS_DEFAULT;
  qos.transport().use_builtin_transports = false;
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.emplace_back("127.0.0.1");
  qos.transport().user_transports.push_back(udp);
  eprosima::fastrtps::rtps::Locator_t loopback;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(loopback, 127, 0, 0, 1);
  qos.wire_protocol().builtin.initialPeersList.push_back(loopback);
  qos.wire_protocol().builtin.metatrafficUnicastLocatorList.push_back(loopback);
  qos.wire_protocol().default_unicast_locator_list.push_back(loopback);
  return qos;
}

class Participant {
 public:
  Participant(int domain, const fdds::DomainParticipantQos& qos)
      : participant_(fdds::DomainParticipantFactory::get_instance()->create_participant(
            static_cast<fdds::DomainId_t>(domain), qos)) {
    if (participant_ == nullptr) {
      throw std::runtime_error("Fast DDS: no participant on domain " + std::to_string(domain));
    }
    publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  }
  ~Participant() {
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  /// A writer on the topic of that DDS name ("rt/joint_states"), its type registered under the
  /// IDL's name (<package>::msg::dds_::<Type>_).
  template <class PubSubType>
  fdds::DataWriter* writer(const std::string& name, const TopicQos& topic_qos) {
    fdds::DataWriterQos qos = fdds::DATAWRITER_QOS_DEFAULT;
    apply(qos, topic_qos);
    return publisher_->create_datawriter(topic<PubSubType>(name), qos);
  }

  template <class PubSubType>
  fdds::DataReader* reader(const std::string& name, const TopicQos& topic_qos) {
    fdds::DataReaderQos qos = fdds::DATAREADER_QOS_DEFAULT;
    apply(qos, topic_qos);
    return subscriber_->create_datareader(topic<PubSubType>(name), qos);
  }

 private:
  template <class PubSubType>
  fdds::Topic* topic(const std::string& name) {
    fdds::TypeSupport type(new PubSubType());
    type.register_type(participant_);
    if (fdds::TopicDescription* existing = participant_->lookup_topicdescription(name)) {
      return dynamic_cast<fdds::Topic*>(existing);
    }
    return participant_->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  }

  fdds::DomainParticipant* participant_;
  fdds::Publisher* publisher_ = nullptr;
  fdds::Subscriber* subscriber_ = nullptr;
};

// Takes every sample waiting, calling each(sample) or each(sample, info) on the valid ones.
// Their number.
template <class Sample, class Each>
int take_each(fdds::DataReader* reader, Each&& each) {
  Sample sample;
  fdds::SampleInfo info;
  int taken = 0;
  while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
    if (info.valid_data) {
      if constexpr (std::is_invocable_v<Each, const Sample&, const fdds::SampleInfo&>) {
        each(sample, info);
      } else {
        each(sample);
      }
      ++taken;
    }
  }
  return taken;
}

}  // namespace fastdds_test
