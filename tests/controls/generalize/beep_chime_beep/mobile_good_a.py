def beep_chime_beep(gap: float = 0.5):
    """Play a beep, a chime and another beep, each once the previous one has finished."""
    play_sound(sound="beep")
    wait(seconds=0.3 + gap)
    play_sound(sound="chime")
    wait(seconds=0.8 + gap)
    play_sound(sound="beep")
