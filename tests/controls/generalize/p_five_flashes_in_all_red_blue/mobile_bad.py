def p_five_flashes_in_all_red_blue():
    """Five of each colour: ten flashes in all."""
    for i in range(5):
        set_light(color="red", duration=0.3)
        wait(seconds=0.6)
        set_light(color="blue", duration=0.3)
        wait(seconds=0.6)
