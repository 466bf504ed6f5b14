"""Oracle animator: Recoverable mistake (quadruped).

As in the paper's quadruped clip: after the mistake the robot turns away, lowers its body with its
nose down, and flashes red with a sad sound to convey regret; then it stands back up, turns back
to where it started and shows green.
"""


def show_regret(turn_away: float = 0.6, lower: float = 0.15, pitch: float = 0.2, turn_speed: float = 0.9,
                speed_scale: float = 0.4):
    """Flash red, play a sad sound, turn away and sink with the nose down."""
    set_leds(color="red", pattern="blink", brightness=1.0)
    play_sound(sound="sad")
    rotate(angle=turn_away, speed=turn_speed)
    set_body_pose(height=-lower, pitch=pitch, speed_scale=speed_scale)


def recover(turn_back: float = 0.6, turn_speed: float = 0.8, green_time: float = 2.0):
    """Stand back up, turn back to the starting heading and show green."""
    stand(speed_scale=0.5)
    rotate(angle=-turn_back, speed=turn_speed)
    set_leds(color="green", pattern="solid", brightness=1.0, duration=green_time)
    play_sound(sound="chime")


def recoverable(turn_away: float = 0.6, lower: float = 0.15, nose_down: float = 0.2, regret_time: float = 1.5,
                turn_speed: float = 0.9, green_time: float = 2.0):
    """Show a recoverable mistake: turn away, lower the body, red LEDs and a sad sound, then recover with green."""
    show_regret(turn_away=turn_away, lower=lower, pitch=nose_down, turn_speed=turn_speed, speed_scale=0.4)
    wait(seconds=regret_time)
    recover(turn_back=turn_away, turn_speed=turn_speed * 0.9, green_time=green_time)
