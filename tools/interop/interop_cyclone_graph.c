/* A plain Cyclone DDS C program against a running sonoservo graph, built from idl/ with idlc and
 * sharing no code with sonoservo: it reads rt/probe/image and rt/robot/cmd_twist, publishes one
 * target on rt/servo/target (a desired probe pose) and waits until rt/servo/status reports that
 * target reached. Exit 0 when it saw >= 25 images, >= 100 commands and the target reached.
 *
 *   usage: interop_cyclone_graph DOMAIN TARGET_ID X Y Z QX QY QZ QW TOLERANCE [SECONDS]
 *   loopback: CYCLONEDDS_URI=file://.../bringup/dds/cyclonedds_loopback.xml */
#include "geometry_msgs.h"
#include "sensor_msgs.h"
#include "sonoservo_msgs.h"

#include <dds/dds.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static dds_entity_t check(dds_entity_t entity, const char* what) {
  if (entity < 0) {
    fprintf(stderr, "interop_cyclone_graph: %s: %s\n", what, dds_strretcode(entity));
    exit(2);
  }
  return entity;
}

static dds_entity_t reader(dds_entity_t participant, const dds_topic_descriptor_t* type, const char* name, int latched) {
  dds_entity_t topic = check(dds_create_topic(participant, type, name, NULL, NULL), name);
  dds_qos_t* qos = dds_create_qos();
  if (latched) {
    dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
    dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  } else {
    dds_qset_reliability(qos, DDS_RELIABILITY_BEST_EFFORT, 0);
  }
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  dds_entity_t r = check(dds_create_reader(participant, topic, qos, NULL), name);
  dds_delete_qos(qos);
  return r;
}

/* Takes everything available; returns how many valid samples, calling on_sample for each. */
static int drain(dds_entity_t r, void (*on_sample)(const void*, void*), void* context) {
  int count = 0;
  void* samples[1] = {NULL};
  dds_sample_info_t infos[1];
  while (dds_take(r, samples, infos, 1, 1) == 1) {
    if (infos[0].valid_data) {
      ++count;
      if (on_sample) on_sample(samples[0], context);
    }
    dds_return_loan(r, samples, 1);
    samples[0] = NULL;
  }
  return count;
}

struct Progress {
  unsigned target_id;
  int reached;
};

static void on_status(const void* sample, void* context) {
  const sonoservo_msgs_msg_dds__ServoStatus_* s = sample;
  struct Progress* p = context;
  /* STATE_CONVERGED = 2, STATE_FINISHED = 5 (sonoservo_msgs.idl) */
  if (s->target_id == p->target_id && (s->state == 2 || s->state == 5)) p->reached = 1;
}

int main(int argc, char** argv) {
  if (argc < 11) {
    fprintf(stderr, "usage: %s DOMAIN TARGET_ID X Y Z QX QY QZ QW TOLERANCE [SECONDS]\n", argv[0]);
    return 2;
  }
  const dds_domainid_t domain = (dds_domainid_t)atoi(argv[1]);
  struct Progress progress = {(unsigned)atoi(argv[2]), 0};
  const int seconds = argc > 11 ? atoi(argv[11]) : 60;

  dds_entity_t participant = check(dds_create_participant(domain, NULL, NULL), "participant");
  dds_entity_t images = reader(participant, &sensor_msgs_msg_dds__Image__desc, "rt/probe/image", 0);
  dds_entity_t commands = reader(participant, &geometry_msgs_msg_dds__TwistStamped__desc, "rt/robot/cmd_twist", 0);
  dds_entity_t status = reader(participant, &sonoservo_msgs_msg_dds__ServoStatus__desc, "rt/servo/status", 1);

  dds_entity_t target_topic = check(dds_create_topic(participant, &sonoservo_msgs_msg_dds__ServoTarget__desc,
                                                     "rt/servo/target", NULL, NULL), "target topic");
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  dds_entity_t writer = check(dds_create_writer(participant, target_topic, qos, NULL), "target writer");
  dds_delete_qos(qos);

  sonoservo_msgs_msg_dds__ServoTarget_ target;
  memset(&target, 0, sizeof target);
  target.header.frame_id = "world";
  target.target_id = progress.target_id;
  target.feature_set = "";
  target.has_pose = true;
  target.pose.position.x = atof(argv[3]);
  target.pose.position.y = atof(argv[4]);
  target.pose.position.z = atof(argv[5]);
  target.pose.orientation.x = atof(argv[6]);
  target.pose.orientation.y = atof(argv[7]);
  target.pose.orientation.z = atof(argv[8]);
  target.pose.orientation.w = atof(argv[9]);
  target.tolerance = atof(argv[10]);
  check(dds_write(writer, &target), "write target");

  int image_count = 0, command_count = 0;
  const dds_time_t end = dds_time() + DDS_SECS(seconds);
  while (dds_time() < end && !(progress.reached && image_count >= 25 && command_count >= 100)) {
    dds_sleepfor(DDS_MSECS(5));
    image_count += drain(images, NULL, NULL);
    command_count += drain(commands, NULL, NULL);
    drain(status, on_status, &progress);
  }
  printf("interop_cyclone_graph: images %d commands %d target %u reached %d\n", image_count, command_count,
         progress.target_id, progress.reached);
  dds_delete(participant);
  return progress.reached && image_count >= 25 && command_count >= 100 ? 0 : 1;
}
