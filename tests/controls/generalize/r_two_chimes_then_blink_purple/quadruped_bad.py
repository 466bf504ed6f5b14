def r_two_chimes_then_blink_purple():
    """Blinks purple first and plays the chimes during the blinking (wrong: the blink is not after them)."""
    set_leds(color="purple", pattern="blink", duration=3.0)
    play_sound(sound="chime")
    wait(seconds=0.8)
    play_sound(sound="chime")
    wait(seconds=2.5)
