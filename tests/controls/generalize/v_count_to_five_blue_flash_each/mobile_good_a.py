def v_count_to_five_blue_flash_each():
    """Each number said with a short blue flash as it starts."""
    for word in ["one", "two", "three", "four", "five"]:
        set_light(color="blue", duration=0.3)
        say(text=word)
        wait(seconds=0.2)
