"""Oracle animator: Wake up (mobile robot, asleep).

The robot starts asleep (the scenario's sleeping pose: head hanging down, light off). It dozes a
moment, its "eyes" flutter, then the light strip slowly brightens while the head rises, it looks
around the room left and right, and greets the day with a chime.
"""


def flutter(color: str = "white", brightness: float = 0.3):
    """A sleepy blink: the light flickers on dimly and off again."""
    set_light(color=color, brightness=brightness)
    wait(seconds=0.15)
    lights_off()
    wait(seconds=0.4)


def rise_with_light(from_tilt: float = 0.7, color: str = "white", rise_time: float = 3.0, steps: int = 8):
    """Raise the head to level over `rise_time` seconds while the light comes up step by step."""
    speed = max(0.1, from_tilt / rise_time)
    for i in range(steps):
        level = (i + 1) / steps
        set_light(color=color, brightness=level)
        tilt_head(angle=from_tilt * (1.0 - level), speed=speed)


def look_around(angle: float = 0.8, speed: float = 1.0):
    """Look to the left, then to the right, then straight ahead."""
    pan_head(angle=angle, speed=speed)
    wait(seconds=0.3)
    pan_head(angle=-angle, speed=speed)
    wait(seconds=0.3)
    pan_head(angle=0.0, speed=speed)


def wake(sleep_tilt: float = 0.7, rise_time: float = 3.0, look_angle: float = 0.8, look_speed: float = 1.0,
         eye_color: str = "white", asleep_for: float = 1.0):
    """Wake up from sleep (head down at `sleep_tilt`, light off): eyes flutter, the light slowly comes up as the
    head rises, the robot looks around and chimes."""
    wait(seconds=asleep_for)
    flutter(color=eye_color, brightness=0.3)
    rise_with_light(from_tilt=sleep_tilt, color=eye_color, rise_time=rise_time, steps=8)
    wait(seconds=0.3)
    look_around(angle=look_angle, speed=look_speed)
    play_sound(sound="chime")
    set_light(color=eye_color, brightness=1.0)
    wait(seconds=0.5)
