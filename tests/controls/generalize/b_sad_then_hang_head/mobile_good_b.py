def b_sad_then_hang_head(depth: float = 0.45):
    """Sad sound with a dim blue light, a pause after it, then a slow two-stage droop of the head, kept down."""
    set_light(color="blue", pattern="solid", brightness=0.3, duration=3.0)
    play_sound(sound="sad")
    wait(seconds=1.5)
    tilt_head(angle=depth / 2, speed=0.4)
    tilt_head(angle=depth, speed=0.3)
