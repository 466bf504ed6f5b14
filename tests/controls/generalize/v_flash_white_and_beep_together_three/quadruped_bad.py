def v_flash_white_and_beep_together_three():
    """Beeps first and flashes half a second later (one after the other)."""
    for i in range(3):
        play_sound(sound="beep")
        wait(seconds=0.5)
        set_leds(color="white", duration=0.3)
        wait(seconds=0.5)
