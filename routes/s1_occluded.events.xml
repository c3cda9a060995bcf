<?xml version="1.0" encoding="UTF-8"?>
<!-- Scripted events for experiments/s1_occluded.sumocfg: those of s1.events.xml, and V1
     hidden from the ego for its whole lane change (paper, Section IV-C: "we removed the
     entire lane-change maneuver from the observed trajectory (but keeping the short
     lane-follow segment before the lane change)"). The hiding starts with V1's first
     lateral motion after the cut-in request and ends when it is in the right lane. -->
<events>
    <event id="v1_cut_in_mode" vehicle="V1" edge="E_west" pos="94.0" action="setLaneChangeMode" mode="256"/>
    <event id="v1_cut_in"      vehicle="V1" edge="E_west" pos="94.0" action="changeLane" lane="0" duration="5.0"/>
    <event id="v1_occluded"    vehicle="V1" edge="E_west" pos="94.0" action="hide" maneuver="lane_change"/>
</events>
