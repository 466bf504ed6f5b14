def v_flash_white_and_beep_together_three():
    """Each beep comes after its flash is over (not at the same moment)."""
    for i in range(3):
        set_light(color="white", duration=0.4)
        wait(seconds=0.5)
        play_sound(sound="beep")
        wait(seconds=0.5)
