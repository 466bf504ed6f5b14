"""Oracle animator: Unrecoverable mistake (mobile robot).

The robot slumps: a sad sound, the light turns red and stays red, the head droops slowly and
sinks low and a little to the side, and it holds that dejected pose.
"""


def slump(tilt: float = 0.7, turn: float = 0.25, speed: float = 0.35):
    """Let the head sink slowly to a low, slightly turned-away droop."""
    tilt_head(angle=tilt * 0.4, speed=speed * 2.0)
    pan_head(angle=turn, speed=speed)
    tilt_head(angle=tilt, speed=speed)


def unrecoverable(sink_tilt: float = 0.7, turn_away: float = 0.25, sink_speed: float = 0.35,
                  hold: float = 3.0, red_brightness: float = 0.6):
    """Show an unrecoverable mistake: sad sound, a red light that stays on, the head sinks and stays down."""
    look_forward(speed=1.5)
    set_light(color="red", pattern="solid", brightness=1.0)
    play_sound(sound="sad")
    slump(tilt=sink_tilt, turn=turn_away, speed=sink_speed)
    set_light(color="red", pattern="solid", brightness=red_brightness)
    wait(seconds=hold)
