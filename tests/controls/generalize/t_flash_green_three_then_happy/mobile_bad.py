def t_flash_green_three_then_happy():
    """Only two green flashes before the happy sound (wrong count)."""
    for i in range(2):
        set_light(color="green", duration=0.3)
        wait(seconds=0.6)
    play_sound(sound="happy")
    wait(seconds=1.0)
