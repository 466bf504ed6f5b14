def v_flash_white_and_beep_together_three():
    """Beep and LEDs on at once, LEDs off by hand, longer gaps."""
    for i in range(3):
        play_sound(sound="beep")
        set_leds(color="white")
        wait(seconds=0.5)
        leds_off()
        wait(seconds=0.7)
