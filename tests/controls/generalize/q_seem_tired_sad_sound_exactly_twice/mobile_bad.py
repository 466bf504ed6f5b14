def q_seem_tired_sad_sound_exactly_twice():
    """Droops and sighs three times (wrong: exactly twice)."""
    tilt_head(angle=0.5, speed=0.5)
    for i in range(3):
        play_sound(sound="sad")
        wait(seconds=1.5)
    tilt_head(angle=0.0, speed=0.5)
