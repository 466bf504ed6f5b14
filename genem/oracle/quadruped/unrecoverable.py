"""Oracle animator: Unrecoverable mistake (quadruped).

As in the paper's quadruped clip: a sad sound, the LEDs turn red and stay red, the robot lowers
its height slowly and bows forwards, and it holds that pose.
"""


def sink_and_bow(lower: float = 0.22, bow: float = 0.3, speed_scale: float = 0.25):
    """Sink slowly in two stages: first down, then down further with the nose bowed."""
    set_body_pose(height=-lower * 0.5, pitch=bow * 0.3, speed_scale=speed_scale * 1.5)
    set_body_pose(height=-lower, pitch=bow, speed_scale=speed_scale)


def unrecoverable(lower: float = 0.22, bow: float = 0.3, sink_speed: float = 0.25, hold: float = 3.0,
                  red_brightness: float = 0.6):
    """Show an unrecoverable mistake: sad sound, red LEDs that stay on, sink low with a bow and hold it."""
    set_leds(color="red", pattern="solid", brightness=1.0)
    play_sound(sound="sad")
    sink_and_bow(lower=lower, bow=bow, speed_scale=sink_speed)
    set_leds(color="red", pattern="solid", brightness=red_brightness)
    wait(seconds=hold)
