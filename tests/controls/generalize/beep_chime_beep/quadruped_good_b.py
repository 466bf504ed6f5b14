def beep_chime_beep(pause: float = 0.2):
    """Sound the three tones from a list, in order, waiting for each to end plus a short pause."""
    tones = ["beep", "chime", "beep"]
    for i in range(len(tones)):
        play_sound(sound=tones[i])
        wait(seconds=(0.8 if tones[i] == "chime" else 0.3) + pause)
