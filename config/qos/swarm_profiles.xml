<?xml version="1.0" encoding="UTF-8"?>
<!--
  QoS profiles of the swarm programs (Fast DDS 2.9 XML). Every program loads this file
  explicitly: from its option, dash-dash qos FILE, else from $FASTRTPS_DEFAULT_PROFILES_FILE,
  else from config/qos/swarm_profiles.xml relative to build/bin.

  Network rule: the default participant profile keeps ALL traffic on this host. Its only
  transport is UDP restricted to the loopback interface (interface whitelist 127.0.0.1, so
  discovery multicast never leaves through a real interface). Built-in transports are off,
  so nothing else is opened.

  No shared-memory transport: in Debian's Fast DDS 2.9.1 a process killed (SIGKILL) while
  it holds the lock of a shared-memory port can make the other processes' next lock on that
  port throw boost::interprocess_exception "Interprocess mutex timeout" on a Fast DDS
  thread, which ends them (std::terminate): a UAV killed mid-mission took the ground
  station down (loopback_killed_onboard, about 1 run in 10). Fixed upstream after 2.9
  (eProsima/Fast-DDS#3759, "some mutex locks could throw an unhandled timeout exception";
  backported to 2.6, 2.10, 2.11, not to 2.9). Nothing can catch an exception thrown on the
  library's own threads, so the transport is not used. UDP on 127.0.0.1 carries a step's
  states (at most about 5 KiB) and a model (about 80 KB, in fragments) well.
  Data sharing is OFF in every writer and reader profile below, for the same reason: by
  default (AUTO) Fast DDS 2.9 passes the samples of plain types between processes on one
  host through its own segments in /dev/shm, whatever the transport, with the same lock
  flaw: an onboard process SIGKILLed while it held a segment's lock made the ground station
  die of boost::interprocess_exception (trust_rejoin_lockstep, 2026-12-16, with data
  sharing off only for the actions). With it off everywhere, no fast_datasharing_* segment
  is created (tests/dds/check_no_shm.sh).
  A multi-host profile is below; it is never the default and must be chosen on purpose
  (SWARM_DDS_PARTICIPANT_PROFILE=swarm_participant_multihost).
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>swarm_udp_loopback</transport_id>
        <type>UDPv4</type>
        <!-- Only the loopback interface: this machine may send to 127.0.0.1 only. -->
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <!-- A port-less initial peer (the default profile's 127.0.0.1 below) means the
             metatraffic ports of participant indices 0..59 of the domain: 60 participants
             per domain on this host (the first 60 to start; a later one still finds those,
             and they find it). 60 is near the most that fits: Fast DDS refuses to create a
             participant when a peer port would pass 65535, and domain 232's last port
             is 7400 + 250 x 232 + 10 + 2 x 59 + 1 = 65529. -->
        <maxInitialPeersRange>60</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="swarm_participant" is_default_profile="true">
      <rtps>
        <!-- No built-in transports: only UDP on 127.0.0.1 (above), local to this host. -->
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>swarm_udp_loopback</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <!-- Participant lease 3 s instead of 20 s: a killed process is unmatched
                 (its writers removed) within a few seconds; the per-UAV loss is detected
                 much earlier through writer liveliness (500 ms, below). -->
            <leaseDuration>
              <sec>3</sec>
            </leaseDuration>
            <!-- Announce three times per lease, so one lost announcement is harmless. -->
            <leaseAnnouncement>
              <sec>1</sec>
            </leaseAnnouncement>
          </discovery_config>
          <!-- Participant discovery by unicast only, to the initial peers (127.0.0.1, the
               ports of participant indices 0..59, see maxInitialPeersRange): a metatraffic
               unicast locator given here means Fast DDS opens no metatraffic multicast
               socket. With multicast, every announcement reached a participant twice, on
               its multicast and its unicast socket, each with its own receive thread, and
               with DDS Security Fast DDS 2.9.1 ran the two in its SecurityManager at once:
               in some secure starts of 3 UAVs at once one participant's authentication
               never completed and that UAV was never seen (docs/checks.md, "One UAV never
               discovered", has the counts of tests/dds/startup_repro.py; races of that code
               were fixed upstream after 2.9.1: eProsima/Fast-DDS#3362, #4188, #4268). -->
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>

    <!-- Optional, never the default: UDP on every interface for UAVs on other hosts.
         Secure: the programs refuse it without a DDS Security keystore (dash-dash security
         DIR, docs/security.md) unless dash-dash insecure is given. The security properties
         are added by the programs (each identity has its own certificate and permissions). -->
    <participant profile_name="swarm_participant_multihost">
      <rtps>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>3</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- Fast DDS Discovery Server (dash-dash discovery server|client, docs/runtime.md,
         "Scale"): the ground station is the SERVER, every other program a CLIENT that
         talks discovery only with it, instead of every participant announcing itself to
         every other (simple discovery: N x N). Loopback only, like the default profile.
         The server's port is set by the programs per domain D: 7400 + 250 D + 2 (an offset
         the RTPS port mapping leaves unused); the 7402 here is domain 0's. The server's GUID
         prefix is fixed, so the clients know whom they talk to. -->
    <participant profile_name="swarm_participant_ds_server">
      <rtps>
        <prefix>73.77.61.72.6d.2d.64.73.2d.67.73.01</prefix>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>swarm_udp_loopback</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SERVER</discoveryProtocol>
            <leaseDuration><sec>3</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
          <metatrafficUnicastLocatorList>
            <locator>
              <udpv4><address>127.0.0.1</address><port>7402</port></udpv4>
            </locator>
          </metatrafficUnicastLocatorList>
        </builtin>
      </rtps>
    </participant>
    <participant profile_name="swarm_participant_ds_client">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>swarm_udp_loopback</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="73.77.61.72.6d.2d.64.73.2d.67.73.01">
                <metatrafficUnicastLocatorList>
                  <locator>
                    <udpv4><address>127.0.0.1</address><port>7402</port></udpv4>
                  </locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
            <leaseDuration><sec>3</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- Step states (ground station -> UAVs): ONE StepStates sample per step carrying every
         UAV's state, so each UAV gets one delivery and one wake-up per step instead of one
         per UAV (N, not N^2, deliveries per step).
         RELIABLE + KEEP_LAST 1: in lockstep mode a lost step would stall it until the
         timeout, so losses are repaired; with keep-last the writer never blocks (a newer
         step replaces an unacknowledged one), so the realtime loop is never held up by a
         slow reader, and on loopback repairs are rare. A best-effort stream
         would also do on this host; reliable keeps lockstep runs bit-exact under load.
         VOLATILE: an old step is of no use to a UAV that joins later. -->
    <data_writer profile_name="state_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <!-- Not keyed: one instance, holding the newest step (about 5 KiB at most). -->
        <resourceLimitsQos>
          <max_samples>1</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <!-- No heartbeat piggybacked on each sample: with max_samples 1 the history is
             always full, so Fast DDS sent a heartbeat with every step and every UAV's
             reader answered it with an ACKNACK (N per step). The periodic heartbeat below
             (50 ms, only while a sample is unacknowledged) still repairs a lost step within
             one period, as before: a lost sample's piggybacked heartbeat was lost with it.
             At 100 Hz each reader acknowledges once per 50 ms instead of every step. -->
        <disable_heartbeat_piggyback>true</disable_heartbeat_piggyback>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <!-- Heartbeat 50 ms instead of 3 s, so a lost sample is repaired within one step. -->
      <times>
        <heartbeatPeriod><nanosec>50000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <!-- KEEP_ALL, at most 4 samples: samples from writers other than the mission's ground
         station are taken and dropped (onboard_node.cpp). With KEEP_LAST a burst of a
         forger's samples pushed the real step out of the history before it was taken (the
         history is shared by every writer); with KEEP_ALL nothing in the history is ever
         replaced: a sample that finds it full is refused, and the reliable writer sends it
         again after its next heartbeat (50 ms), so a forger can delay the real step but never
         remove it. Every program reading with this profile takes all it holds. -->
    <data_reader profile_name="state_reader">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>4</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>4</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>

    <!-- Action commands (UAV -> ground station), one instance per UAV (keyed by uav_id):
         reliable, keep-last 1, volatile for the same reasons as the step states; 128
         instances for 128 UAVs (the default of 10 keyed instances is too small for a swarm).
         The ground station validates every sample before use. -->
    <data_writer profile_name="action_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>128</max_samples>
          <max_instances>128</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
        <!-- No heartbeat piggybacked on each action, as for the step states: the previous
             action is still unacknowledged when the next is written (the ground station
             acknowledges on heartbeats), so Fast DDS sent a heartbeat with every action and
             the ground station answered each with an ACKNACK, one more datagram per UAV and
             step (seen by hand with strace on one onboard at 30 UAVs, 100 Hz: an ACKNACK for
             nearly every action with it, only those answering the 50 ms heartbeat without;
             the counts were not kept; docs/scale.md). The periodic heartbeat below repairs a lost
             action within 50 ms, as before. -->
        <disable_heartbeat_piggyback>true</disable_heartbeat_piggyback>
      </qos>
      <times>
        <heartbeatPeriod><nanosec>50000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <!-- KEEP_ALL, at most 4 samples per UAV: actions from a writer not bound to their uav_id
         are taken and refused (gs_node.cpp). With KEEP_LAST 4 a forger's burst of actions for
         a UAV (it answers every step it sees; after a wait for a core, several at once)
         pushed the real UAV's action out of the instance before the ground station took it,
         and that UAV was flown with its failsafe action for one step (trust_forged_uav under
         ASan, in a few runs by hand; docs/checks.md). With KEEP_ALL a sample is never replaced: one that finds
         the instance full is refused and sent again by its reliable writer after the next
         heartbeat (50 ms), so a forger can delay a real action but never remove it.
         max_samples is max_instances x max_samples_per_instance (128 x 4): the history can
         never be full while an instance has room, so the samples of other uav_ids (a
         flood for 125 unknown ids) never take a known UAV's 4. The ground station takes
         them at once and drops them; its inbox keeps room for each UAV of the mission
         (Inbox::add_action, controller.hpp), so they cannot push a known one out there
         either (issue 21). -->
    <data_reader profile_name="action_reader">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>512</max_samples>
          <max_instances>128</max_instances>
          <max_samples_per_instance>4</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <!-- The mission (ground station -> UAVs). RELIABLE + TRANSIENT_LOCAL + KEEP_LAST 1:
         every sample is complete, so the last one is all that a UAV starting late needs,
         and the writer keeps it for such late joiners.
         Liveliness MANUAL_BY_TOPIC, 500 ms lease: the ground station asserts it every
         50 ms from its loop (ten chances per lease: at 30% packet loss, 100 ms lapsed the
         lease one to nine times per mission in tests/netns, 50 ms never in five), so each
         onboard process sees a killed or hung ground station within about 0.5 s and goes
         to its failsafe (docs/runtime.md); not AUTOMATIC, for the reason given at
         status_writer (eProsima/Fast-DDS#4373). -->
    <data_writer profile_name="mission_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness>
          <kind>MANUAL_BY_TOPIC</kind>
          <lease_duration><nanosec>500000000</nanosec></lease_duration>
        </liveliness>
      </qos>
      <!-- Heartbeat 100 ms instead of 3 s: a late joiner (a restarted UAV) whose first
           delivery of the kept mission is lost gets it repaired within 0.1 s, not 3 s. -->
      <times>
        <heartbeatPeriod><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <!-- Depth 4: missions from writers other than the ground station flying this UAV's
         mission are taken and ignored; they cannot push its abort out of the history. -->
    <!-- KEEP_ALL, at most 4 samples, for the reason given at action_reader: a forger's
         missions cannot replace the real ground station's start or abort before it is taken. -->
    <data_reader profile_name="mission_reader">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>4</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>4</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <!-- The reader must ask for transient-local to receive the kept sample. -->
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness>
          <kind>MANUAL_BY_TOPIC</kind>
          <lease_duration><nanosec>500000000</nanosec></lease_duration>
        </liveliness>
      </qos>
    </data_reader>

    <!-- Agent status (UAV -> ground station), one instance per UAV. TRANSIENT_LOCAL: a
         ground station started after the UAVs still sees that they are ready.
         Liveliness MANUAL_BY_TOPIC with a 500 ms lease: the onboard loop asserts it every
         50 ms (see mission_writer), so a killed or hung onboard process is noticed within
         about 0.5 s, long before the participant lease; the ground station flags it and
         flies it with the failsafe action. Not AUTOMATIC: in Fast DDS 2.9 any other live participant's
         automatic writers keep every automatic writer of the same reader "alive"
         (eProsima/Fast-DDS#4373, fixed in later releases), so with several UAVs a killed
         one was never reported; per-writer manual liveliness does not have that flaw. -->
    <data_writer profile_name="status_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>128</max_samples>
          <max_instances>128</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness>
          <kind>MANUAL_BY_TOPIC</kind>
          <lease_duration><nanosec>500000000</nanosec></lease_duration>
        </liveliness>
      </qos>
      <!-- Heartbeat every 250 ms instead of the default 3 s: a status written before the
           ground station's reader matched (transient local: a UAV, or another participant
           claiming its id, that reported before the ground station started) reaches it
           within one period. With 3 s the ground station decided its start without it
           (trust_conflict_lockstep, 3 of 5 runs); it waits at most 1.5 s for a matched
           status writer's first status (gs_node.cpp). -->
      <times>
        <heartbeatPeriod><nanosec>250000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <!-- KEEP_ALL, at most 4 samples per UAV, for the reason given at action_reader: a
         forger's status for a UAV can no longer replace that UAV's real status before the
         ground station has taken it. -->
    <data_reader profile_name="status_reader">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>512</max_samples>
          <max_instances>128</max_instances>
          <max_samples_per_instance>4</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <!-- Requested lease: must be at least the offered 500 ms for the match. -->
        <liveliness>
          <kind>MANUAL_BY_TOPIC</kind>
          <lease_duration><nanosec>500000000</nanosec></lease_duration>
        </liveliness>
      </qos>
    </data_reader>

    <!-- Mission status (ground station -> operators). TRANSIENT_LOCAL + KEEP_LAST 1:
         swarm-ctl status gets the latest status as soon as it matches. -->
    <data_writer profile_name="mission_status_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_writer>
    <data_reader profile_name="mission_status_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

    <!-- Operator commands (swarm-ctl -> ground station). RELIABLE: a command must arrive.
         VOLATILE: it is meant for the ground station running now, never for a later one.
         KEEP_LAST 4: a few commands in quick succession are all delivered. -->
    <data_writer profile_name="command_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_writer>
    <!-- KEEP_ALL, at most 4 samples: forged commands cannot replace an operator's abort
         before the ground station has taken it (see action_reader). -->
    <data_reader profile_name="command_reader">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>4</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>4</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>

    <!-- Model files deployed over the air (swarm-ctl deploy -> UAVs), one instance per UAV
         (keyed by uav_id), about 80 KB each (IDL bound 256 KiB).
         RELIABLE + TRANSIENT_LOCAL + KEEP_LAST 1: the newest model of each UAV is kept for
         a UAV that starts while swarm-ctl still runs; an older one is of no use.
         Memory: history slots are allocated on demand and reused (DYNAMIC_REUSABLE), so a
         256 KiB bound costs
         memory only when models arrive (a UAV takes every model as it arrives and
         ignores the other UAVs': a content filter on uav_id stalled fragmented samples in
         Fast DDS 2.9). ASYNCHRONOUS: a model is larger than one UDP
         datagram and is sent in fragments by Fast DDS's own thread. -->
    <data_writer profile_name="deploy_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>128</max_samples>
          <max_instances>128</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>1</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <publishMode><kind>ASYNCHRONOUS</kind></publishMode>
      </qos>
      <times>
        <heartbeatPeriod><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <!-- KEEP_ALL, for the reason given at action_reader: a forged model (refused by its
         signature on board) cannot replace the real one before the onboard process has
         taken it (KEEP_ALL never replaces; a sample that finds the history full is sent
         again by its reliable writer). One sample per UAV, not two: a sample may be 256 KiB
         and every hosted UAV has its own reader, so at most 128 x 256 KiB = 32 MiB held
         (Fast DDS 2.9 wants max_samples >= max_instances x max_samples_per_instance, and
         every UAV's instance reaches every reader). DYNAMIC_REUSABLE allocates only for
         samples held, and the onboard's deploy worker takes each sample at once (dropping
         the other UAVs' unverified), so the history holds about one sample at a time. -->
    <data_reader profile_name="deploy_reader">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>128</max_samples>
          <max_instances>128</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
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
  </profiles>
</dds>
