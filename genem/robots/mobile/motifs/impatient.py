def impatient(seconds: float = 4.0, color: str = "orange"):
    """Impatient: restless, fed up with waiting (quick glances from side to side, the head bobbing like a tapping
    foot, a restless orange pulse), on the spot.

    seconds: 1.0..15.0 s
    color: colour
    """
    set_light(color=color, pattern="pulse", brightness=0.7, duration=seconds)
    for i in range(max(1, int(seconds / 0.8))):
        pan_head(angle=0.35 if i % 2 == 0 else -0.35, speed=3.0)
        tilt_head(angle=0.15, speed=3.0)
        tilt_head(angle=0.0, speed=3.0)
        wait(seconds=0.4)
    look_forward(speed=2.0)
