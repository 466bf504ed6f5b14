def t_flash_green_three_then_happy():
    """Green flashes switched on and off by hand, then the happy sound."""
    for i in range(3):
        set_leds(color="green", brightness=0.8)
        wait(seconds=0.4)
        leds_off()
        wait(seconds=0.4)
    play_sound(sound="happy")
    wait(seconds=1.1)
