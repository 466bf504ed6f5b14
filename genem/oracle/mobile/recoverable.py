"""Oracle animator: Recoverable mistake (mobile robot).

"Oops": the robot flinches, glances away and drops its head, the light blinks red and a sad sound
plays; after a beat it pulls itself together, looks back up to where it started, and shows green.
"""


def show_regret(look_away: float = 0.6, head_drop: float = 0.45, speed: float = 1.2):
    """Look away to one side and lower the head, with a red blink and a sad sound."""
    set_light(color="red", pattern="blink", brightness=1.0)
    play_sound(sound="sad")
    pan_head(angle=look_away, speed=speed)
    tilt_head(angle=head_drop, speed=speed * 0.6)


def recover(speed: float = 0.8, green_time: float = 2.0):
    """Come back to the starting pose and show a green light."""
    look_forward(speed=speed)
    set_light(color="green", pattern="solid", brightness=1.0, duration=green_time)
    play_sound(sound="chime")


def recoverable(look_away: float = 0.6, head_drop: float = 0.45, regret_time: float = 1.5,
                move_speed: float = 1.2, green_time: float = 2.0):
    """Show a recoverable mistake: look away, head down, red light and a sad sound, then recover with green."""
    look_forward(speed=1.5)
    show_regret(look_away=look_away, head_drop=head_drop, speed=move_speed)
    wait(seconds=regret_time)
    recover(speed=move_speed * 0.7, green_time=green_time)
