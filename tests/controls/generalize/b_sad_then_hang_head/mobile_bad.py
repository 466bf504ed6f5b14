def b_sad_then_hang_head(depth: float = 0.6):
    """Hang the head while the sad sound plays (wrong: it was to wait until the sound had finished)."""
    play_sound(sound="sad")
    tilt_head(angle=depth, speed=0.5)
    wait(seconds=1.0)
