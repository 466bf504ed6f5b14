def b_happy_then_sad_dark(up: float = -0.2, down: float = 0.45):
    """Happy sound with the head raised, then the sad sound with the head drooping; no lights."""
    tilt_head(angle=up, speed=1.0)
    play_sound(sound="happy")
    wait(seconds=1.0)
    tilt_head(angle=down, speed=0.6)
    play_sound(sound="sad")
    wait(seconds=1.3)
    look_forward(speed=0.8)
