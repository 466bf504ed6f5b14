def t_flash_green_three_then_happy():
    """Three short green flashes of the LEDs, then the happy sound."""
    for i in range(3):
        set_leds(color="green", duration=0.3)
        wait(seconds=0.6)
    play_sound(sound="happy")
    wait(seconds=1.0)
