def r_two_chimes_then_blink_purple():
    """Two chimes, one after the other, then a purple blink that turns itself off after 3 s."""
    play_sound(sound="chime")
    wait(seconds=0.8)
    play_sound(sound="chime")
    wait(seconds=0.8)
    set_light(color="purple", pattern="blink", duration=3.0)
    wait(seconds=3.2)
