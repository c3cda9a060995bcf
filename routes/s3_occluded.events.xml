<?xml version="1.0" encoding="UTF-8"?>
<!-- Scripted events for experiments/s3_occluded.sumocfg: those of s3.events.xml, and V1
     hidden from the ego for its whole lane change from the inner to the outer ring lane
     (paper, Section IV-C), keeping the lane following on R_NW before it. -->
<events>
    <event id="v1_to_outer" vehicle="V1" edge="R_WS" pos="0.0" action="changeLane" lane="0" duration="6.0"/>
    <event id="v1_occluded" vehicle="V1" edge="R_WS" pos="0.0" action="hide" maneuver="lane_change"/>
    <event id="v1_brake"    vehicle="V1" edge="R_WS" pos="6.0" action="slowDown" speed="5.0" duration="2.0"/>
    <event id="v1_go"       vehicle="V1" edge="R_WS" pos="6.0" delay="2.0" action="setSpeed" speed="-1"/>
</events>
