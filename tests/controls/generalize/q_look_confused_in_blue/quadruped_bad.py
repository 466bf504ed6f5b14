def q_look_confused_in_blue():
    """Only lights blue and plays the confused sound (wrong: nothing it does looks confused)."""
    set_leds(color="blue")
    play_sound(sound="confused")
    wait(seconds=1.5)
    leds_off()
