def l_half_metre_thrice_chime_each_stop(step: float = 0.5):
    """Steps forward with translate, pausing for the chime each time."""
    translate(forward=step, speed=0.3)
    play_sound(sound="chime")
    wait(seconds=1.2)
    translate(forward=step, speed=0.3)
    play_sound(sound="chime")
    wait(seconds=1.2)
    translate(forward=step, speed=0.3)
    play_sound(sound="chime")
