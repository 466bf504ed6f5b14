def b_sad_then_hang_head(depth: float = 0.6, sound_s: float = 1.2):
    """Play the sad sound, wait for it to end, then let the head droop and stay down."""
    play_sound(sound="sad")
    wait(seconds=sound_s)
    tilt_head(angle=depth, speed=0.5)
    wait(seconds=1.0)
