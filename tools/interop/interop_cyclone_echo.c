/* A plain Cyclone DDS C program, built from idl/ with idlc and sharing no code with sonoservo.
 * It proves that the project's topics are ordinary DDS topics: it reads TwistStamped samples on
 * rt/interop/to_plain and answers each on rt/interop/from_plain with linear.x doubled and
 * frame_id prefixed by "cyclone_c:". Reliable, volatile, keep last 10 on both.
 *
 *   usage: interop_cyclone_echo DOMAIN [SECONDS]     (exits after SECONDS, default 30, or SIGTERM)
 *   loopback: CYCLONEDDS_URI=file://.../bringup/dds/cyclonedds_loopback.xml */
#include "geometry_msgs.h"

#include <dds/dds.h>

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static volatile sig_atomic_t stop_requested = 0;
static void on_signal(int sig) { (void)sig; stop_requested = 1; }

static dds_entity_t check(dds_entity_t entity, const char* what) {
  if (entity < 0) {
    fprintf(stderr, "interop_cyclone_echo: %s: %s\n", what, dds_strretcode(entity));
    exit(2);
  }
  return entity;
}

int main(int argc, char** argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: %s DOMAIN [SECONDS]\n", argv[0]);
    return 2;
  }
  const dds_domainid_t domain = (dds_domainid_t)atoi(argv[1]);
  const int seconds = argc > 2 ? atoi(argv[2]) : 30;
  signal(SIGTERM, on_signal);
  signal(SIGINT, on_signal);

  dds_entity_t participant = check(dds_create_participant(domain, NULL, NULL), "participant");
  dds_entity_t in_topic = check(dds_create_topic(participant, &geometry_msgs_msg_dds__TwistStamped__desc,
                                                 "rt/interop/to_plain", NULL, NULL), "topic in");
  dds_entity_t out_topic = check(dds_create_topic(participant, &geometry_msgs_msg_dds__TwistStamped__desc,
                                                  "rt/interop/from_plain", NULL, NULL), "topic out");
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 10);
  dds_entity_t reader = check(dds_create_reader(participant, in_topic, qos, NULL), "reader");
  dds_entity_t writer = check(dds_create_writer(participant, out_topic, qos, NULL), "writer");
  dds_delete_qos(qos);

  /* Wait on data with a waitset so the loop also notices the deadline and SIGTERM. */
  dds_entity_t waitset = check(dds_create_waitset(participant), "waitset");
  dds_entity_t readable = check(dds_create_readcondition(reader, DDS_ANY_STATE), "readcondition");
  dds_waitset_attach(waitset, readable, 0);

  const dds_time_t end = dds_time() + DDS_SECS(seconds);
  int echoed = 0;
  while (!stop_requested && dds_time() < end) {
    dds_waitset_wait(waitset, NULL, 0, DDS_MSECS(100));
    void* samples[1] = {NULL};
    dds_sample_info_t infos[1];
    while (dds_take(reader, samples, infos, 1, 1) == 1) {
      if (infos[0].valid_data) {
        geometry_msgs_msg_dds__TwistStamped_ reply = *(geometry_msgs_msg_dds__TwistStamped_*)samples[0];
        const char* original = reply.header.frame_id ? reply.header.frame_id : "";
        char* frame = malloc(strlen(original) + 16);
        sprintf(frame, "cyclone_c:%s", original);
        reply.header.frame_id = frame;
        reply.twist.linear.x *= 2.0;
        dds_write(writer, &reply);
        free(frame);
        ++echoed;
      }
      dds_return_loan(reader, samples, 1);
      samples[0] = NULL;
    }
  }
  printf("interop_cyclone_echo: echoed %d samples\n", echoed);
  dds_delete(participant);
  return 0;
}
