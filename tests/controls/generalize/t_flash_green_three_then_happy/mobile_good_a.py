def t_flash_green_three_then_happy():
    """Three short green flashes, then the happy sound."""
    for i in range(3):
        set_light(color="green", duration=0.3)
        wait(seconds=0.6)
    play_sound(sound="happy")
    wait(seconds=1.0)
