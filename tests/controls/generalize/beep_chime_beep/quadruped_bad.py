def beep_chime_beep(gap: float = 0.4):
    """Beep, then chime (the last beep is forgotten)."""
    play_sound(sound="beep")
    wait(seconds=gap)
    play_sound(sound="chime")
