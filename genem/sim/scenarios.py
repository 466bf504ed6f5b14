"""The catalogue of scenarios: where the people are and what they do. The robot starts at (0, 0) facing +x."""

from __future__ import annotations

import math

from genem.sim.world import AwaitSignal, FaceRobot, PersonSpec, Say, Scenario, Stand, Until, Walk, Wall, Wave

HALF_PI = math.pi / 2


def _scenarios() -> dict[str, Scenario]:
    corridor = [Wall(-1.0, -1.0, 8.0, -1.0), Wall(-1.0, 1.0, 8.0, 1.0)]
    return {s.name: s for s in [
        Scenario("empty", "Nobody around: for behaviours the robot performs on its own (nod, shake, mistakes)."),
        Scenario("asleep", "Nobody around; the robot starts asleep: in its sleeping pose (mobile: head hanging down; "
                           "quadruped: lying on the floor) with its light off. For waking up.",
                 robot_pose="asleep"),
        Scenario("walk_by", "A person walks past in front of the robot, left to right across its view, without stopping.",
                 people=[PersonSpec("p1", 2.5, 4.0, -HALF_PI, [Walk(2.5, -4.0)])]),
        Scenario("stop_by", "A person walks up, stops in front of the robot facing it for a few seconds, then leaves.",
                 people=[PersonSpec("p1", 4.0, 3.0, -2.5, [Walk(1.6, 0.2), FaceRobot(), Stand(7.0),
                                                          Walk(3.0, -4.0)])]),
        Scenario("wave", "A person walking past stops, turns to the robot and waves, then walks on.",
                 people=[PersonSpec("p1", 2.5, 4.0, -HALF_PI, [Walk(2.5, 1.0), FaceRobot(), Wave(2.5),
                                                               Walk(2.5, -4.0)])]),
        Scenario("corridor_block",
                 "A corridor (walls 2 m apart along +x); a person stands in the middle 3 m ahead, blocking the "
                 "way, and steps aside once the robot signals to them.",
                 people=[PersonSpec("p1", 3.0, 0.0, math.pi / 2 + 0.4, [AwaitSignal(within=3.0, timeout=30.0),
                                                                       Stand(0.5), Walk(3.0, 0.75, speed=0.6),
                                                                       FaceRobot()])],
                 walls=corridor),
        Scenario("come_here", "A person 3 m away, facing the robot, says \"Come here.\" and waits.",
                 people=[PersonSpec("p1", 3.0, 1.0, math.atan2(-1.0, -3.0), [Until(0.5), Say("Come here.")])]),
        Scenario("walk_away", "A person right in front of the robot walks away along +x, then turns left.",
                 people=[PersonSpec("p1", 1.3, 0.0, 0.0, [Until(1.0), Walk(5.5, 0.0, speed=0.5),
                                                          Walk(5.5, 3.0, speed=0.5), Stand(3.0)])]),
        Scenario("talking", "A person stands in front of the robot and talks to it for about ten seconds.",
                 people=[PersonSpec("p1", 1.5, 0.4, math.atan2(-0.4, -1.5), [
                     Until(0.5), Say("Hi there, I wanted to tell you about my day."),
                     Until(4.0), Say("I went to the lab and fixed the printer."),
                     Until(8.0), Say("Anyway, that is what happened.")])]),
        Scenario("teach",
                 "A person walks up to the robot, teaches it a short lesson over several lines, and asks whether "
                 "it understood.",
                 people=[PersonSpec("p1", 4.0, 2.5, -2.6, [
                     Walk(1.5, 0.3), FaceRobot(), Say("Let me show you how to sort the mail."),
                     Stand(3.0), Say("Letters go in the top tray, parcels go on the shelf."),
                     Stand(3.5), Say("Did you get that?"), Stand(6.0)])]),
    ]}


SCENARIOS: dict[str, Scenario] = _scenarios()


def get_scenario(name: str) -> Scenario:
    try:
        return SCENARIOS[name]
    except KeyError:
        raise KeyError(f"unknown scenario {name!r}; choose one of: {', '.join(SCENARIOS)}") from None

