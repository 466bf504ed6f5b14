def q_seem_tired_sad_sound_exactly_twice():
    """Lets the head droop slowly, sighs with the sad sound twice, then lifts it again."""
    tilt_head(angle=0.5, speed=0.5)
    play_sound(sound="sad")
    wait(seconds=1.5)
    play_sound(sound="sad")
    wait(seconds=1.5)
    tilt_head(angle=0.0, speed=0.5)
