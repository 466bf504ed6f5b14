def q_mid_update_busy_mail_lesson():
    """Keeps a slow orange 'busy' pulse going all along and looks at them as they arrive, quietly."""
    set_light(color="orange", pattern="pulse", duration=14.0)
    p = wait_for_person(max_distance=2.0, timeout=10.0)
    if p is None:
        return
    look_at_person(person=p)
    wait(seconds=10.0)
