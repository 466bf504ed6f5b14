"""Oracle animator: Wake up (quadruped, asleep).

The robot starts asleep (the scenario's sleeping pose: lying flat on the floor, LEDs off). It dozes
a moment, then wakes: the LEDs flicker and slowly brighten while it pushes itself up from lying to
sitting, it stretches (a forward bow, then leaning back), stands up, twists to look around to each
side and chimes.
"""


def flutter(color: str = "white", brightness: float = 0.3):
    """A sleepy blink: the LEDs flicker on dimly and off again."""
    set_leds(color=color, brightness=brightness)
    wait(seconds=0.15)
    leds_off()
    wait(seconds=0.4)


def rise_to_sit(color: str = "white", steps: int = 6, speed_scale: float = 0.15):
    """Push up from lying to sitting in `steps` slow steps while the LEDs brighten to full."""
    for i in range(steps):
        level = (i + 1) / steps
        set_leds(color=color, brightness=level)
        set_body_pose(height=-0.35 + 0.15 * level, pitch=-0.25 * level, speed_scale=speed_scale)


def stretch(bow_pitch: float = 0.3, lean_back: float = 0.2, speed_scale: float = 0.35, hold: float = 0.5):
    """A stretch: bow forwards (nose down, body low), then lean back."""
    set_body_pose(height=-0.12, pitch=bow_pitch, speed_scale=speed_scale)
    wait(seconds=hold)
    set_body_pose(height=-0.05, pitch=-lean_back, speed_scale=speed_scale)
    wait(seconds=hold * 0.6)


def look_around(angle: float = 0.45, speed_scale: float = 0.5):
    """Twist the body on planted feet to look to the left, then to the right, then ahead, nose slightly up."""
    set_body_pose(yaw=angle, pitch=-0.08, speed_scale=speed_scale)
    wait(seconds=0.3)
    set_body_pose(yaw=-angle, pitch=-0.08, speed_scale=speed_scale)
    wait(seconds=0.3)
    set_body_pose(yaw=0.0, pitch=0.0, speed_scale=speed_scale)


def wake(eye_color: str = "white", rise_steps: int = 6, rise_speed: float = 0.15, asleep_for: float = 1.0,
         look_angle: float = 0.45, look_speed: float = 0.5, stretch_pitch: float = 0.3):
    """Wake up from lying asleep: LEDs slowly come up as the robot rises from lying to sitting, stretches, stands
    and looks around."""
    wait(seconds=asleep_for)
    flutter(color=eye_color, brightness=0.3)
    rise_to_sit(color=eye_color, steps=rise_steps, speed_scale=rise_speed)
    sit(speed_scale=0.3)
    wait(seconds=0.4)
    stretch(bow_pitch=stretch_pitch, lean_back=0.2, speed_scale=0.35, hold=0.5)
    stand(speed_scale=0.5)
    look_around(angle=look_angle, speed_scale=look_speed)
    play_sound(sound="chime")
    set_leds(color=eye_color, brightness=1.0)
    wait(seconds=0.5)
