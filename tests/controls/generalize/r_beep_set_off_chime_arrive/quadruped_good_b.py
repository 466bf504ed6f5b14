def r_beep_set_off_chime_arrive():
    """Beeps as it sets off at a slow pace, drives the metre in two halves, and chimes on arrival."""
    play_sound(sound="beep")
    walk(distance=0.5, speed=0.3)
    walk(distance=0.5, speed=0.3)
    wait(seconds=0.2)
    play_sound(sound="chime")
    wait(seconds=1.0)
