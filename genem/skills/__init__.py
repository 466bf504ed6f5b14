"""The learned-skill library: saved behaviours, their versions, export/import, and what composition needs."""

from genem.skills.library import LearnedSkill, SkillError, SkillLibrary, callable_code, default_home

__all__ = ["LearnedSkill", "SkillError", "SkillLibrary", "callable_code", "default_home"]
