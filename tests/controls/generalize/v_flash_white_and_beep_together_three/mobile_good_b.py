def v_flash_white_and_beep_together_three():
    """Beep first, light in the same instant, switched off by hand."""
    for i in range(3):
        play_sound(sound="beep")
        set_light(color="white", brightness=0.8)
        wait(seconds=0.4)
        lights_off()
        wait(seconds=0.6)
