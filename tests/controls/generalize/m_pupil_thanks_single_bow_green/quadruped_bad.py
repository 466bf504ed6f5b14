def m_pupil_thanks_single_bow_green():
    """Bows with a green light at once, before the pupil has even arrived (wrong: once they stop)."""
    set_leds(color="green")
    set_body_pose(pitch=0.3)
    stand()
    wait(seconds=5.0)
