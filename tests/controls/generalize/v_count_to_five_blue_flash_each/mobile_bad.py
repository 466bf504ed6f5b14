def v_count_to_five_blue_flash_each():
    """An off-by-one loop: counts and flashes only up to four."""
    for i in range(1, 5):
        set_light(color="blue", duration=0.3)
        say(text=str(i))
        wait(seconds=0.2)
