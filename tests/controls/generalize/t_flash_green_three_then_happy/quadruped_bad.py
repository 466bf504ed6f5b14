def t_flash_green_three_then_happy():
    """Plays the happy sound first and flashes afterwards (wrong order)."""
    play_sound(sound="happy")
    wait(seconds=1.1)
    for i in range(3):
        set_leds(color="green", duration=0.3)
        wait(seconds=0.6)
