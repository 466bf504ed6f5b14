def v_flash_white_and_beep_together_three():
    """LED flash and beep together, three times."""
    for i in range(3):
        set_leds(color="white", duration=0.3)
        play_sound(sound="beep")
        wait(seconds=0.8)
