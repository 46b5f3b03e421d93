<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Ariadne's DDS configuration: the ONE place for transports and per-topic QoS.
  * participant profiles: chosen with -dds-profile / ARIADNE_DDS_PROFILE
      default  shared memory (16 MB segment) + UDPv4 with 4 MB socket buffers
      udp      UDPv4 only, 4 MB socket buffers (what crosses between hosts; also used in tests)
  * data_writer / data_reader profiles are named after their topic (components/dds/dds/Topics.hpp);
    a writer or reader is created with the profile of its topic's name.
  Data sharing is OFF everywhere: Fast DDS would otherwise pick it on its own for the bounded
  types (odometry, goals, ...) between processes of one host, bypassing the transports that the
  participant profile names (a "udp" run would not be UDP).
  Why each QoS is what it is: docs/interfaces.md. Measured Fast DDS 2.9 behaviour:
  ../../docs/benchmarks.md (## DDS transport).
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <!-- A 721x256 scan is about 1.7 MB: the default 512 KB segment makes every scan wait for
           room; 16 MB holds several scans in flight. -->
      <transport_descriptor>
        <transport_id>ariadne_shm</transport_id>
        <type>SHM</type>
        <segment_size>16777216</segment_size>
        <port_queue_capacity>1024</port_queue_capacity>
      </transport_descriptor>
      <!-- 4 MB socket buffers (net.core.rmem_max/wmem_max must allow it): with the defaults a
           fragmented 1 MB sample overruns the receive buffer and is repaired slowly. -->
      <transport_descriptor>
        <transport_id>ariadne_udp</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="default" is_default_profile="true">
      <rtps>
        <sendSocketBufferSize>4194304</sendSocketBufferSize>
        <listenSocketBufferSize>4194304</listenSocketBufferSize>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>ariadne_shm</transport_id>
          <transport_id>ariadne_udp</transport_id>
        </userTransports>
      </rtps>
    </participant>

    <participant profile_name="udp">
      <rtps>
        <sendSocketBufferSize>4194304</sendSocketBufferSize>
        <listenSocketBufferSize>4194304</listenSocketBufferSize>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>ariadne_udp</transport_id>
        </userTransports>
      </rtps>
    </participant>

    <!-- ===================== scanner ===================== -->

    <!-- Scans: every one must arrive (RELIABLE), and a late or restarted mapper gets the latest
         ones (TRANSIENT_LOCAL). KEEP_ALL with max_samples 4 instead of KEEP_LAST: under a burst a
         KEEP_LAST writer overwrites scans the reader has not acknowledged yet (measured: 25 of 200
         arrived with KEEP_LAST 10); KEEP_ALL makes write() wait for room instead, up to
         max_blocking_time (5 s, longer than a scan takes; the default 100 ms timed out writes
         of large samples). The reader's KEEP_ALL (max 8) pushes back on the writer rather than
         dropping. Scans are unbounded types, so the memory policy must reallocate. -->
    <data_writer profile_name="ariadne/scan">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>4</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>4</max_samples_per_instance>
          <allocated_samples>1</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>5</sec><nanosec>0</nanosec></max_blocking_time>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="ariadne/scan">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>8</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>8</max_samples_per_instance>
          <allocated_samples>1</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <!-- Scan requests: a command that must not be lost in the discovery race, so TRANSIENT_LOCAL
         depth 1 (only the latest request matters). A restarted sensor may see the last request
         again: the sensor serves a request_id once and the mapper ignores scans it did not ask for. -->
    <data_writer profile_name="ariadne/scan_request">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_writer>
    <data_reader profile_name="ariadne/scan_request">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

    <!-- Scan status: every state change must arrive in order; a late reader sees recent ones.
         A 1 s liveliness lease tells the mapper that the sensor died (a scan takes seconds, the
         robot stands meanwhile: a longer lease than the motor's 150 ms costs no safety and is
         robust against a starved scheduler while the sensor computes a scan). -->
    <!-- MANUAL_BY_TOPIC on both sides, asserted by the sensor every 300 ms from its own thread:
         Fast DDS 2.9.1 asserts every remote writer a reader tracks as AUTOMATIC when an AUTOMATIC
         assertion arrives from any participant (eProsima/Fast-DDS#4373), and a reader tracks
         its writers with the reader's own kind. With AUTOMATIC (or only the writer MANUAL) and
         the motor alive, a SIGKILLed sensor stayed "alive" until the participant lease (20 s). -->
    <data_writer profile_name="ariadne/scan_status">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>20</depth></historyQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness>
          <kind>MANUAL_BY_TOPIC</kind>
          <lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration>
          <announcement_period><sec>0</sec><nanosec>300000000</nanosec></announcement_period>
        </liveliness>
      </qos>
    </data_writer>
    <data_reader profile_name="ariadne/scan_status">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>20</depth></historyQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness>
          <kind>MANUAL_BY_TOPIC</kind>
          <lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration>
        </liveliness>
      </qos>
    </data_reader>

    <!-- ===================== motor ===================== -->

    <!-- Odometry: a small stream (the motor publishes at 50 Hz). Depth 100 = 2 s of it, enough
         that a reader stalled for a moment loses nothing; a late reader gets the recent poses.
         The 200 ms deadline flags a motor that stopped publishing (requested_deadline_missed). -->
    <data_writer profile_name="ariadne/odometry">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>100</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>100</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>100</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <deadline><period><sec>0</sec><nanosec>200000000</nanosec></period></deadline>
      </qos>
    </data_writer>
    <data_reader profile_name="ariadne/odometry">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>100</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>100</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>100</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <deadline><period><sec>0</sec><nanosec>200000000</nanosec></period></deadline>
      </qos>
    </data_reader>

    <!-- Motion goals: VOLATILE on purpose: a restarted motor must never execute a stale goal.
         Liveliness AUTOMATIC with a 150 ms lease (asserted every 50 ms): when the goal's writer
         (the mapper) dies or its host drops off the network, the motor's reader reports
         liveliness lost within the lease and the motor stops: the 200 ms watchdog.
         The writer must wait for the motor to match before it sends a goal. -->
    <data_writer profile_name="ariadne/motion_goal">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>10</depth></historyQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>150000000</nanosec></lease_duration>
          <announcement_period><sec>0</sec><nanosec>50000000</nanosec></announcement_period>
        </liveliness>
      </qos>
    </data_writer>
    <data_reader profile_name="ariadne/motion_goal">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>10</depth></historyQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>150000000</nanosec></lease_duration>
        </liveliness>
      </qos>
    </data_reader>

    <!-- Motion status: every transition must arrive (RELIABLE, depth 20 against overwrite); a
         restarted mapper learns the state of the last goal (TRANSIENT_LOCAL). A 500 ms liveliness
         lease tells the mapper that the motor died during a drive. -->
    <data_writer profile_name="ariadne/motion_status">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>20</depth></historyQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>500000000</nanosec></lease_duration>
          <announcement_period><sec>0</sec><nanosec>150000000</nanosec></announcement_period>
        </liveliness>
      </qos>
      <!-- 100 ms heartbeats (only while a status is unacknowledged): the abort the watchdog
           wrote into a cut link reaches the mapper 0.1 s after the link is back, not 3 s. -->
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="ariadne/motion_status">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>20</depth></historyQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>500000000</nanosec></lease_duration>
        </liveliness>
      </qos>
    </data_reader>

    <!-- Stop: RELIABLE and VOLATILE (a stop is about now; a restarted motor starts stopped). -->
    <!-- 100 ms heartbeats (Fast DDS sends them only while a sample is unacknowledged): a Stop
         written into a cut link is repaired 0.1 s after the link is back, not at the default
         3 s period, and the mapper, which waits for its acknowledgment before it resumes,
         learns it as fast (docs/deployment.md, "Link faults"). -->
    <data_writer profile_name="ariadne/stop">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>10</depth></historyQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="ariadne/stop">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>10</depth></historyQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>

    <!-- Ground truth (simulation only, read by the evaluation): like odometry, without deadline. -->
    <data_writer profile_name="ariadne/ground_truth_pose">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>100</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>100</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>100</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_writer>
    <data_reader profile_name="ariadne/ground_truth_pose">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>100</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>100</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>100</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

    <!-- ===================== mapper ===================== -->

    <!-- Pose corrections: one per registered scan; the motor needs the latest (TRANSIENT_LOCAL). -->
    <data_writer profile_name="ariadne/pose_correction">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>10</depth></historyQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_writer>
    <data_reader profile_name="ariadne/pose_correction">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>10</depth></historyQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

    <!-- Map, objects: each sample is the whole current state, so only the latest matters
         (KEEP_LAST 1) and a late observer gets it at once (TRANSIENT_LOCAL). -->
    <data_writer profile_name="ariadne/map">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="ariadne/map">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <data_writer profile_name="ariadne/objects">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="ariadne/objects">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <!-- Plans: one per planning round, kept for a late observer (the mission log). -->
    <data_writer profile_name="ariadne/plan">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>10</depth></historyQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="ariadne/plan">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>10</depth></historyQos></topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>
  </profiles>
</dds>
